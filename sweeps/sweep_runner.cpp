#include "sweeps/sweep_runner.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "models/parameter_error.hpp"
#include "reports/progress_bar.hpp"
#include "sweeps/analyze_job.hpp"
#include "sweeps/parallel_executor.hpp"

namespace vmc {

namespace fs = std::filesystem;

namespace {

std::string formatNumber(double x) {
  if (std::isnan(x)) return "";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string csvQuoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

/// Number of CSV fields in a line (quotes respected).
size_t fieldCount(const std::string& line) {
  size_t fields = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) ++fields;
  }
  return fields;
}

std::string header(const SweepSpec& spec) {
  std::string h = "index";
  for (const SweepParameter& p : spec.parameters) h += "," + p.name;
  for (const std::string& o : spec.outputs) h += "," + o;
  return h + ",error";
}

std::string row(const SweepSpec& spec, long index, const std::vector<double>& point) {
  std::string r = std::to_string(index);
  for (double v : point) r += "," + formatNumber(v);
  std::string error;
  std::vector<double> outputs;
  try {
    outputs = spec.evaluate(point);
  } catch (const std::exception& e) {
    error = e.what();
  }
  for (size_t k = 0; k < spec.outputs.size(); ++k) r += "," + (error.empty() ? formatNumber(outputs[k]) : "");
  return r + "," + csvQuoted(error);
}

std::string journalPrefix(const std::string& out_csv) { return fs::path(out_csv).filename().string() + ".journal."; }

std::vector<fs::path> journals(const std::string& out_csv) {
  std::vector<fs::path> found;
  const fs::path dir = fs::absolute(out_csv).parent_path();
  if (!fs::exists(dir)) return found;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().rfind(journalPrefix(out_csv), 0) == 0) found.push_back(entry.path());
  return found;
}

/// Every complete journal line, by point index (a line cut by a kill has no newline or too few fields).
std::map<long, std::string> readJournals(const std::string& out_csv, size_t fields) {
  std::map<long, std::string> rows;
  for (const fs::path& path : journals(out_csv)) {
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    size_t start = 0;
    for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
      const std::string line = text.substr(start, end - start);
      if (line.empty() || fieldCount(line) != fields) continue;
      try {
        rows.emplace(std::stol(line.substr(0, line.find(','))), line);
      } catch (const std::exception&) {
      }
    }
  }
  return rows;
}


}  // namespace

SweepSummary runSweep(const SweepSpec& spec, const SweepOptions& options, const ProcessGroup& group) {
  if (options.threads < 1) throw ParameterError("j", options.threads, "needs at least one thread");
  const std::vector<std::vector<double>> points = spec.points();
  const std::string head = header(spec);
  const size_t fields = fieldCount(head);
  if (!options.resume && !journals(options.out_csv).empty())
    throw ParameterError("out", "journals of an interrupted sweep exist next to " + options.out_csv +
                                    ": run with --resume to finish it, or delete them");
  group.barrier();  // every rank has looked before any rank writes
  std::map<long, std::string> done = options.resume ? readJournals(options.out_csv, fields) : std::map<long, std::string>{};

  std::vector<long> todo;
  for (long i = group.rank(); i < static_cast<long>(points.size()); i += group.size())
    if (!done.count(i)) todo.push_back(i);
  SweepSummary summary;
  summary.points = static_cast<long>(points.size());
  summary.reused = static_cast<long>(done.size());

  const fs::path journal = fs::absolute(options.out_csv).parent_path() /
                           (journalPrefix(options.out_csv) + std::to_string(group.rank()) + "." +
                            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::FILE* out = std::fopen(journal.c_str(), "ab");
  if (!out) throw std::runtime_error("cannot write " + journal.string());
  std::mutex write_lock;
  std::atomic<long> completed{0};
  const ProgressBar progress(options.progress && group.rank() == 0, "vmc sweep");
  const long total = static_cast<long>(todo.size());
  try {
    runParallel(todo.size(), options.threads, [&](size_t k) {
      const std::string line = row(spec, todo[k], points[todo[k]]) + "\n";
      std::lock_guard<std::mutex> lock(write_lock);
      std::fwrite(line.data(), 1, line.size(), out);
      std::fflush(out);  // in the kernel's hands from here: survives SIGKILL of this process
      const long done_now = ++completed;
      progress.update(static_cast<double>(done_now) / total, std::to_string(done_now) + "/" + std::to_string(total) + " points");
    });
  } catch (...) {
    std::fclose(out);
    throw;
  }
  std::fclose(out);
  summary.computed = completed;
  group.barrier();  // all ranks' journals complete

  if (group.rank() == 0) {
    const std::map<long, std::string> all = readJournals(options.out_csv, fields);
    if (static_cast<long>(all.size()) != summary.points)
      throw std::runtime_error("sweep: " + std::to_string(all.size()) + " of " + std::to_string(summary.points) +
                               " points in the journals; the journals are kept, rerun with --resume");
    const std::string tmp = options.out_csv + ".tmp";
    {
      std::ofstream csv(tmp, std::ios::binary);
      csv << head << "\n";
      for (const auto& [index, line] : all) {
        csv << line << "\n";
        summary.failed += line.back() != ',' ? 1 : 0;  // the last field, error, is empty on success
      }
      if (!csv) throw std::runtime_error("cannot write " + tmp);
    }
    fs::rename(tmp, options.out_csv);
    for (const fs::path& j : journals(options.out_csv)) fs::remove(j);
  }
  group.barrier();
  return summary;
}

}  // namespace vmc
