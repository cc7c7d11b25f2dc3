#include "sweeps/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <string_view>

#include "io/checked_write.hpp"
#include "io/csv.hpp"
#include "models/parameter_error.hpp"
#include "reports/progress_bar.hpp"
#include "sweeps/parallel_executor.hpp"
#include "sweeps/sweep_record.hpp"

namespace vmc {

namespace fs = std::filesystem;

namespace {

constexpr const char* kJournalHeader = "# vmc sweep journal, record ";

std::string header(const SweepSpec& spec) {
  std::string h = "index";
  for (const SweepParameter& p : spec.parameters) h += "," + p.name;
  for (const std::string& o : spec.outputs) h += "," + o;
  return h + ",error";
}

bool isSweepHeader(const std::string& line) {
  return line.rfind("index,", 0) == 0 && line.size() >= 12 && line.compare(line.size() - 6, 6, ",error") == 0;
}

std::string row(const SweepSpec& spec, long index, const std::vector<double>& point) {
  std::string r = std::to_string(index);
  for (double v : point) r += "," + exactNumber(v);
  std::string error;
  std::vector<double> outputs;
  try {
    outputs = spec.evaluate(point);
  } catch (const std::exception& e) {
    error = e.what();
  }
  for (size_t k = 0; k < spec.outputs.size(); ++k) r += "," + (error.empty() ? exactNumber(outputs[k]) : "");
  return r + "," + csvQuoted(error);
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text;
  std::error_code ec;
  if (const uintmax_t size = fs::file_size(path, ec); !ec) text.reserve(size);
  char block[1 << 16];
  while (in.read(block, sizeof block) || in.gcount() > 0) text.append(block, static_cast<size_t>(in.gcount()));
  return text;
}

std::string journalPrefix(const fs::path& csv) { return csv.filename().string() + ".journal."; }
fs::path recordPath(const fs::path& csv) { return csv.parent_path() / (journalPrefix(csv) + "record"); }

std::vector<fs::path> journals(const fs::path& csv) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(csv.parent_path(), ec))
    if (entry.path().filename().string().rfind(journalPrefix(csv), 0) == 0 && entry.path() != recordPath(csv))
      found.push_back(entry.path());
  return found;
}

/// Journal rows by point index, as views into the journals' texts (held here). The final merge
/// moves every row of the sweep on rank 0 while the other ranks wait: a map of copied lines (and
/// every field copied to find the index) was 0.66 of its 0.77 s on an 800 000-point sweep.
struct JournalRows {
  std::vector<std::string> texts;
  std::vector<std::string_view> rows;  ///< one per point; empty where no journal has it
  long count = 0;                      ///< rows present
};

/// Every complete journal line (a line cut by a kill has no newline or too few fields), the first
/// of each index. Refuses (ParameterError) a journal of another record and, with check_points, a
/// row that is not the spec's point of its index: stale rows are never mixed in. The final merge
/// skips that check: it read the older journals' rows at the start (checked then) and this run
/// wrote the rest; formatting every parameter again was a third of that serial merge on rank 0.
JournalRows readJournals(const fs::path& csv, size_t fields, const std::string& hash,
                         const std::vector<std::vector<double>>& points, bool check_points) {
  JournalRows journal;
  journal.rows.resize(points.size());
  const std::vector<fs::path> paths = journals(csv);
  journal.texts.reserve(paths.size());  // the views below point into these strings: no reallocation
  std::vector<std::string_view> f;
  for (const fs::path& path : paths) {
    const std::string_view text = journal.texts.emplace_back(readText(path));
    const size_t first_end = text.find('\n');
    if (first_end == std::string_view::npos) continue;  // killed before its header was out: nothing in it
    const std::string_view first = text.substr(0, first_end);
    if (first != kJournalHeader + hash)
      throw ParameterError("--resume", "journal " + path.filename().string() + " was written for another spec or vmc version (" +
                                           std::string(first) + "; this sweep's record is " + hash + "): delete it");
    size_t start = first_end + 1;
    for (size_t end; (end = text.find('\n', start)) != std::string_view::npos; start = end + 1) {
      const std::string_view line = text.substr(start, end - start);
      splitCsvFields(line, f);
      if (f.size() != fields) continue;
      long index = -1;
      const std::from_chars_result r = std::from_chars(f[0].data(), f[0].data() + f[0].size(), index);
      if (f[0].empty() || r.ec != std::errc() || r.ptr != f[0].data() + f[0].size() || index < 0 ||
          index >= static_cast<long>(points.size()))
        throw ParameterError("--resume", "journal " + path.filename().string() + " has a row for point '" + std::string(f[0]) +
                                             "', which this sweep of " + std::to_string(points.size()) + " points does not have");
      for (size_t k = 0; check_points && k < points[index].size(); ++k)
        if (f[1 + k] != exactNumber(points[index][k]))
          throw ParameterError("--resume", "journal " + path.filename().string() + " has point " + std::string(f[0]) + " at " +
                                               std::string(f[1 + k]) + " where the spec's point is at " +
                                               exactNumber(points[index][k]) + ": delete the journals");
      if (journal.rows[index].empty()) journal.rows[index] = line, ++journal.count;
    }
  }
  return journal;
}

/// Refuses to resume from journals that were not computed from this very spec.
void checkResumable(const fs::path& csv, const SweepRecord& record, bool have_journals) {
  if (!fs::exists(recordPath(csv))) {
    if (have_journals)
      throw ParameterError("--resume", "the journals beside " + csv.filename().string() +
                                           " carry no record of their spec (an older vmc wrote them): delete them and start again");
    return;
  }
  const std::string changes = recordChanges(parseRecord(readText(recordPath(csv))), record);
  if (!changes.empty())
    throw ParameterError("--resume", "the spec changed since the journals were written: " + changes +
                                         "; restore it, or delete the journals and run without --resume");
}

/// The merged CSV (every point's row present), written as a whole or not at all.
long writeCsvFile(const fs::path& csv, const std::string& head, const std::vector<std::string_view>& rows) {
  AtomicFile out(csv);
  std::string buffer = head + "\n";
  long failed = 0;
  for (const std::string_view line : rows) {
    buffer.append(line).push_back('\n');
    failed += line.back() != ',' ? 1 : 0;  // the last field, error, is empty on success
    if (buffer.size() > (1u << 20)) out.write(buffer), buffer.clear();
  }
  out.write(buffer);
  out.commit();
  return failed;
}

}  // namespace

OutputPath checkSweepOutput(const std::string& typed, const std::string& option) {
  OutputPath path = resolveOutputPath(typed, option);
  std::error_code ec;
  const fs::file_status status = fs::status(path.absolute, ec);
  if (path.typed_as_folder || fs::is_directory(status))
    throw ParameterError(path.shown, "is a folder; a sweep writes one CSV file (e.g. " + option + " " +
                                         (path.absolute / "sweep.csv").lexically_relative(fs::current_path()).string() + ")");
  if (fs::exists(status)) {
    if (!fs::is_regular_file(status)) throw ParameterError(path.shown, "exists and is not a regular file");
    std::ifstream in(path.absolute);
    std::string first;
    std::getline(in, first);
    if (!isSweepHeader(first))
      throw ParameterError(path.shown, "exists and is not a vmc sweep CSV; refusing to replace it (choose another name)");
  }
  return path;
}

SweepSummary runSweep(const SweepSpec& spec, const SweepOptions& options, const ProcessGroup& group) {
  if (options.threads < 1) throw ParameterError("j", options.threads, "needs at least one thread");
  const fs::path& csv = options.out_csv;
  const std::vector<std::vector<double>> points = spec.points();
  const std::string head = header(spec);
  const size_t fields = splitCsvLine(head).size();
  const SweepRecord record = sweepRecord(spec);
  const std::string hash = recordHash(record);
  const bool have_journals = !journals(csv).empty(), have_record = fs::exists(recordPath(csv));
  if (!options.resume && (have_journals || have_record))
    throw ParameterError(options.shown, "journals of an interrupted sweep exist beside it: run with --resume to finish "
                                        "it, or delete them");
  JournalRows done;
  done.rows.resize(points.size());
  if (options.resume) {
    checkResumable(csv, record, have_journals);
    done = readJournals(csv, fields, hash, points, /*check_points=*/true);
  }
  group.barrier();  // every rank has looked before any rank writes
  if (group.rank() == 0 && !have_record) {
    AtomicFile file(recordPath(csv));
    file.write(recordText(record));
    file.commit();
  }

  // Every rank lists the same missing points; chunks of them go to whichever rank and thread asks
  // next (a shared counter), so ranks stay busy whatever the points cost. Small chunks keep the
  // tail short, at least one per ~20 asks per worker keeps the counter's traffic low.
  std::vector<long> todo;
  for (long i = 0; i < static_cast<long>(points.size()); ++i)
    if (done.rows[i].empty()) todo.push_back(i);
  const long total = static_cast<long>(todo.size());
  const long chunk = std::clamp<long>(total / (20L * group.size() * options.threads), 1, 256);
  SweepSummary summary;
  summary.points = static_cast<long>(points.size());
  summary.reused = done.count;

  const fs::path journal_path = csv.parent_path() / (journalPrefix(csv) + std::to_string(group.rank()) + "." +
                                                     std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  AppendFile journal(journal_path);
  journal.write(kJournalHeader + hash + "\n");
  std::mutex write_lock;
  std::atomic<long> completed{0};
  std::atomic<bool> stop{false};
  SharedCounter next_chunk(group), finished(group);  // finished: every rank's points, for rank 0's progress
  const ProgressBar progress(options.progress && group.rank() == 0, "vmc sweep");
  runParallel(static_cast<size_t>(options.threads), options.threads, [&](size_t) {
    try {
      for (long first; !stop && (first = next_chunk.fetchAdd(chunk)) < total;) {
        long done_here = 0;
        for (long k = first; k < std::min(first + chunk, total) && !stop; ++k, ++done_here) {
          const std::string line = row(spec, todo[k], points[todo[k]]) + "\n";
          const std::lock_guard<std::mutex> lock(write_lock);
          journal.write(line);  // one write(2): in the kernel's hands from here, survives SIGKILL of this process
          ++completed;
        }
        // Once per chunk, not per point: each add is a round trip to rank 0's window, which cost
        // more than a 50 us analysis point and made 2 ranks slower than one (issue 10 part 3).
        const long all_ranks = finished.fetchAdd(done_here) + done_here;
        const std::lock_guard<std::mutex> lock(write_lock);
        progress.update(static_cast<double>(all_ranks) / total, std::to_string(all_ranks) + "/" + std::to_string(total) + " points");
      }
    } catch (...) {
      stop = true;
      throw;
    }
  });
  journal.close();
  summary.computed = completed;
  group.barrier();  // all ranks' journals complete

  if (group.rank() == 0) {
    done = {};  // its rows are read again with the rest: the journals' texts are held only once
    const JournalRows all = readJournals(csv, fields, hash, points, /*check_points=*/false);
    if (all.count != summary.points)
      throw std::runtime_error("sweep: " + std::to_string(all.count) + " of " + std::to_string(summary.points) +
                               " points in the journals; the journals are kept, rerun with --resume");
    summary.failed = writeCsvFile(csv, head, all.rows);
    for (const fs::path& j : journals(csv)) fs::remove(j);
    fs::remove(recordPath(csv));
  }
  group.barrier();
  return summary;
}

}  // namespace vmc
