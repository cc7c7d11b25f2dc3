// A deterministic fuzz test of the vmc binary (issue 9, "In CI"): hundreds of mutated inputs per
// run — flags with NaN, +-inf, 0, -0, 1e308, denormals, empty and huge strings; TOML configs, sweep
// and tune specs (seeded from tests/fuzz/corpus/) with deleted keys, wrong types, wrong matrix
// shapes, truncated files, binary junk and duplicates — each run with a timeout in an empty folder.
//
// Every run must: end by exiting (no signal, no timeout, no sanitizer report); exit 0, 1, 2 or 3;
// exit 2 for every input built to be malformed; on exit 2 print exactly one line on stderr,
// nothing on stdout, and leave its folder empty (no output folder, CSV, journal or staging folder);
// print valid JSON where --json was asked (exit 0 always; a failure may print nothing, never a
// partial object).
//
// The run's seed is printed; VMC_FUZZ_SEED=N replays it, VMC_FUZZ_TIMEOUT=S sets the per-run
// timeout (default 120 s: generous for a sanitizer build on 2 loaded cores).

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

// ------------------------------------------------------------------------------------ running

struct Run {
  bool timed_out = false;
  bool signaled = false;
  int signal = 0;
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

double timeoutSeconds() {
  const char* t = std::getenv("VMC_FUZZ_TIMEOUT");
  return t ? std::atof(t) : 120.0;
}

/// Runs vmc with args (no shell: any bytes pass through) in folder cwd, killing its whole process
/// group at the timeout.
Run runVmc(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& scratch) {
  const fs::path out_file = scratch / "stdout", err_file = scratch / "stderr";
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    if (chdir(cwd.c_str()) != 0) _exit(127);
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(in, 0), dup2(out, 1), dup2(err, 2);
    std::vector<char*> argv;
    static std::string binary = VMC_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  Run r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds());
  int status = 0;
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!r.timed_out) {
    r.signaled = WIFSIGNALED(status);
    r.signal = r.signaled ? WTERMSIG(status) : 0;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

// ------------------------------------------------------------------------------------ cases

struct FuzzCase {
  std::string what;                 ///< the mutation, for the failure message
  std::vector<std::string> args;    ///< after `vmc`; "{FILE}" is replaced by the input file's path
  std::string file_text;            ///< the mutated TOML, if any
  bool malformed = false;           ///< built to be invalid: must exit 2
  bool json = false;                ///< --json asked: stdout must be JSON unless exit 2
};

std::string printable(const std::string& s, size_t max = 120) {
  std::string p;
  for (char c : s.substr(0, max)) p += (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) ? '?' : c;
  return s.size() > max ? p + "...(" + std::to_string(s.size()) + " bytes)" : p;
}

std::string describe(const FuzzCase& c) {
  std::string s = "vmc";
  for (const std::string& a : c.args) s += " '" + printable(a, 60) + "'";
  return s + "  [" + c.what + (c.malformed ? ", malformed" : "") + "]";
}

bool hasSanitizerReport(const std::string& err) {
  return err.find("AddressSanitizer") != std::string::npos || err.find("LeakSanitizer") != std::string::npos ||
         err.find("runtime error:") != std::string::npos || err.find("UndefinedBehaviorSanitizer") != std::string::npos;
}

/// Runs one case in a fresh empty folder and checks every rule; returns "" or what broke.
std::string check(const FuzzCase& c, const fs::path& root, size_t index) {
  const fs::path dir = root / ("case" + std::to_string(index)), work = dir / "work";
  fs::remove_all(dir);
  fs::create_directories(work);
  std::vector<std::string> args = c.args;
  if (!c.file_text.empty() || std::find(args.begin(), args.end(), "{FILE}") != args.end()) {
    const fs::path input = dir / "input.toml";
    std::ofstream(input, std::ios::binary) << c.file_text;
    for (std::string& a : args)
      if (a == "{FILE}") a = input.string();
  }
  const Run r = runVmc(args, work, dir);
  std::string problem;
  const int newlines = static_cast<int>(std::count(r.err.begin(), r.err.end(), '\n'));
  if (r.timed_out) problem = "timed out after " + std::to_string(timeoutSeconds()) + " s";
  else if (r.signaled) problem = "killed by signal " + std::to_string(r.signal);
  else if (hasSanitizerReport(r.err)) problem = "sanitizer report";
  else if (r.exit_code < 0 || r.exit_code > 3) problem = "exit code " + std::to_string(r.exit_code);
  else if (c.malformed && r.exit_code != 2) problem = "malformed input exited " + std::to_string(r.exit_code) + ", not 2";
  else if (r.exit_code == 2 && newlines != 1) problem = "exit 2 with " + std::to_string(newlines) + " lines on stderr";
  else if (r.exit_code == 2 && !r.out.empty()) problem = "exit 2 with output on stdout";
  else if (r.exit_code == 2 && !fs::is_empty(work)) {
    problem = "exit 2 left files behind:";
    for (const auto& e : fs::directory_iterator(work)) problem += " " + e.path().filename().string();
  } else if (c.json && (r.exit_code == 0 || !r.out.empty())) {
    // Exit 0 must print the JSON; a failure (analyze: exit 1 "failed", tune: no feasible point)
    // may print nothing, but never a partial object.
    try {
      if (nlohmann::json::parse(r.out).is_discarded()) problem = "--json printed a discarded value";
    } catch (const std::exception& e) {
      problem = std::string("--json printed invalid JSON: ") + e.what();
    }
  }
  if (problem.empty()) fs::remove_all(dir);
  else {
    problem = describe(c) + "\n    -> " + problem + " (exit " + std::to_string(r.exit_code) + ")\n    stderr: " +
              printable(r.err, 400) + "\n    kept in " + dir.string();
  }
  return problem;
}

// ------------------------------------------------------------------------------------ values

/// Texts no numeric flag accepts: NaN, infinities (but --wenv inf, see flagCase), magnitudes far
/// beyond every documented range, overflowing and non-numeric text.
const std::vector<std::string> kBadNumbers = {
    "nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e308", "-1e308", "1.79e308", "1.7976931348623157e308",
    "1e999", "-1e999", "", "abc", "0x", "1,5", "--", "1e", "0x1p2000", "1e30", "-1e30",
};
/// Texts that may or may not be accepted: 0 is a valid damping, a denormal a valid (zero-like)
/// angle or offset, but no valid mass or frequency.
const std::vector<std::string> kEdgeNumbers = {"0", "-0", "0.0", "-0.0", "1", "-1", "1e-3", "1e6", "5",
                                               "4.9e-324", "-4.9e-324", "1e-308", "2.2250738585072014e-308", " 5", "5 "};

struct Fuzzer {
  std::mt19937_64 rng;
  explicit Fuzzer(uint64_t seed) : rng(seed) {}

  size_t below(size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng); }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[below(v.size())]; }

  std::string hugeString() {
    const size_t n = 1000 + below(100000);
    return chance(0.5) ? std::string(n, '9') : std::string(n, 'x');
  }
  /// A value for a numeric flag and whether it is sure to be rejected.
  std::pair<std::string, bool> numberText() {
    const size_t k = below(10);
    if (k < 6) return {pick(kBadNumbers), true};
    if (k < 7) return {hugeString(), true};
    return {pick(kEdgeNumbers), false};
  }
};

// ------------------------------------------------------------------------------------ flag cases

const std::vector<std::string> kAnalyzeFlags = {"ks", "wn", "zn", "mm", "bs", "kp", "kd", "bw", "mr", "zv", "wv", "wb", "wenv"};

FuzzCase flagCase(Fuzzer& f) {
  FuzzCase c;
  const auto [value, bad] = f.numberText();
  c.malformed = bad;
  switch (f.below(9)) {
    case 0:
    case 1:
    case 2: {  // analyze: one nasty flag, maybe another edge value, maybe an actuator
      const std::string flag = f.pick(kAnalyzeFlags);
      c.args = {"analyze", "--json"};
      if (f.chance(0.4)) c.args.push_back("--actuator=" + f.pick(std::vector<std::string>{"sea", "sea-physical", "ideal", "bandlimited"}));
      if (f.chance(0.3)) c.args.push_back("--" + f.pick(kAnalyzeFlags) + "=" + f.pick(kEdgeNumbers));
      c.args.push_back("--" + flag + "=" + value);
      if (flag == "wenv" && (value == "inf" || value == "Infinity")) c.malformed = false;  // every frequency
      if (f.chance(0.3)) c.args.push_back("--out=res");
      c.json = true;
      c.what = "analyze --" + flag;
      break;
    }
    case 3: {  // locus: the range ends, or the moving parameter
      c.args = {"locus", "--json"};
      if (f.chance(0.2)) {
        c.args.push_back("--param=" + f.pick(std::vector<std::string>{"", "nope", "mm", "WV", std::string(5000, 'w')}));
        c.malformed = true;  // none of these moves the default problem's poles
      } else {
        c.args.push_back(std::string(f.chance(0.5) ? "--from=" : "--to=") + value);
        if (!bad) c.args.push_back("--max-move=0.2");  // a valid locus stays quick
      }
      c.json = true;
      c.what = "locus";
      break;
    }
    case 4: {  // forces trot-support: geometry, mass, a vector entry
      const std::string flag = f.pick(std::vector<std::string>{"l", "w", "h", "a0", "a1", "a2", "mass", "g", "pitch"});
      c.args = {"forces", "trot-support", "--json"};
      if (f.chance(0.3)) {
        c.args.push_back("--joints=0," + value + ",1,0,-0.5,1");
        c.what = "trot-support --joints";
      } else {
        c.args.push_back("--" + flag + "=" + value);
        c.what = "trot-support --" + flag;
      }
      c.json = true;
      break;
    }
    case 5: {  // forces dual-leg
      c.args = {"forces", "dual-leg", "--json"};
      if (f.chance(0.5)) {
        c.args.push_back(std::string(f.chance(0.5) ? "--L1=" : "--L2=") + value);
        c.args.push_back("--joints=-0.3,0.9,0.2,0.25,0.7,-0.4");
      } else {
        c.args.push_back("--joints=-0.3," + value + ",0.2,0.25,0.7,-0.4");
      }
      c.args.push_back("--wrench=3,98.1,-1.5");
      c.json = true;
      c.what = "dual-leg";
      break;
    }
    case 6: {  // saturation single-leg
      c.args = {"saturation", "single-leg", "--json"};
      const size_t k = f.below(3);
      if (k == 0) c.args.push_back("--tau-max=18," + value);
      else if (k == 1) c.args.push_back("--direction=" + value + ",1");
      else c.args.push_back("--L2=" + value);
      c.json = true;
      c.what = "saturation";
      break;
    }
    case 7: {  // sweep and tune: -j (the spec is valid and tiny)
      const bool sweep = f.chance(0.5);
      const std::string j = f.pick(std::vector<std::string>{"0", "-1", "-2147483649", "1025", "99999999999", "abc", "", "1.5"});
      c.args = sweep ? std::vector<std::string>{"sweep", "{FILE}", "-j", j, "--out", "out.csv"}
                     : std::vector<std::string>{"tune", "{FILE}", "--json", "-j", j};
      c.file_text = sweep ? "[[parameter]]\nname = \"wv\"\ngrid = \"list\"\nvalues = [5.0]\n"
                          : "maximize = \"wv\"\nmax_evaluations = 3\n[[variable]]\nname = \"wv\"\nfrom = 1.0\nto = 9.0\n";
      c.malformed = true;
      c.json = !sweep;
      c.what = std::string(sweep ? "sweep" : "tune") + " -j";
      break;
    }
    default: {  // sim: a scenario parameter or the duration; valid runs are 10 ms long
      c.args = {"sim", "foot-vmc", "--json"};
      const size_t k = f.below(3);
      if (k == 0) {
        c.args.push_back("--t-end=" + value);
        c.malformed = bad || value.find('-') == 0 || value == "0" || value == "0.0" || value == "1e6";
        if (!c.malformed) c.args.back() = "--t-end=0.01";
      } else {
        c.args.push_back("--t-end=0.01");
        // Only texts that are not finite numbers: a finite value of a parameter without a
        // stated range may be a long (integrator's) run rather than an input error.
        const std::string v = f.pick(std::vector<std::string>{"nan", "inf", "-inf", "", "abc", "1e999", "5x"});
        c.args.push_back("--set=" + std::string(k == 1 ? "kp_top" : "nonexistent") + "=" + v);
        c.malformed = true;
      }
      c.json = true;
      c.what = "sim";
      break;
    }
  }
  return c;
}

// ------------------------------------------------------------------------------------ TOML cases

struct Seed {
  std::string name, kind, text;  ///< kind: analyze | sweep | tune (the corpus file's first line)
};

std::vector<Seed> corpus() {
  std::vector<Seed> seeds;
  for (const auto& e : fs::directory_iterator(fs::path(VMC_SOURCE_DIR) / "tests" / "fuzz" / "corpus")) {
    Seed s{e.path().filename().string(), "", slurp(e.path())};
    const std::string tag = "# fuzz: ";
    if (s.text.rfind(tag, 0) == 0) s.kind = s.text.substr(tag.size(), s.text.find('\n') - tag.size());
    seeds.push_back(s);
  }
  std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.name < b.name; });
  return seeds;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

bool isKeyLine(const std::string& l) {
  const auto eq = l.find(" = ");
  return eq != std::string::npos && eq > 0 && l[0] != '#' && l[0] != '[';
}

const std::vector<std::string> kIntegerKeys = {"count", "samples", "seed", "starts", "max_evaluations"};

/// One mutation of a corpus seed; malformed says whether it is sure to be invalid.
FuzzCase tomlCase(Fuzzer& f, const Seed& seed) {
  FuzzCase c;
  std::vector<std::string> lines = splitLines(seed.text);
  std::vector<size_t> keys;
  for (size_t i = 0; i < lines.size(); ++i)
    if (isKeyLine(lines[i])) keys.push_back(i);
  const size_t key = keys[f.below(keys.size())];
  const std::string name = lines[key].substr(0, lines[key].find(" = "));
  const size_t kind = f.below(12);
  if (kind == 0) {
    lines.erase(lines.begin() + static_cast<long>(key));
    c.what = "deleted " + name;
  } else if (kind == 1) {
    lines.insert(lines.begin() + static_cast<long>(key) + 1, lines[key]);
    c.what = "duplicated " + name, c.malformed = true;  // TOML forbids redefining a key
  } else if (kind == 2) {
    // A value no key accepts: every key is typed, and NaN, booleans, empty arrays and strings
    // that name nothing are refused wherever they land.
    const std::string v = f.pick(std::vector<std::string>{"nan", "-nan", "true", "[]", "\"x\"", "{}", "\"\"", "[[]]"});
    lines[key] = name + " = " + v;
    c.what = name + " = " + v, c.malformed = true;
  } else if (kind == 3 && std::find(kIntegerKeys.begin(), kIntegerKeys.end(), name) != kIntegerKeys.end()) {
    const std::string v = f.pick(std::vector<std::string>{"4294967298", "2147483650", "-2147483653", "-1", "2.5", "1e308", "100000000000"});
    lines[key] = name + " = " + v;
    c.what = name + " = " + v, c.malformed = true;
  } else if (kind == 3 || kind == 4) {
    const std::string v = f.pick(std::vector<std::string>{"inf", "-inf", "1e308", "-1e308", "4.9e-324", "0", "-0.0", "1e-300", "99999999999999999999"});
    lines[key] = name + " = " + v;
    c.what = name + " = " + v;
    c.malformed = v == "inf" || v == "-inf" || v == "99999999999999999999";  // infinity only for wenv, which the corpus uses as a finite value
    if (name == "wenv" && v == "inf") c.malformed = false;
  } else if (kind == 5) {
    lines.insert(lines.begin() + static_cast<long>(key) + 1, "bogus_key = 1");
    c.what = "unknown key after " + name, c.malformed = true;
  } else if (kind == 6) {
    std::string text = joinLines(lines);
    text.resize(f.below(text.size()));
    c.file_text = text, c.what = "truncated to " + std::to_string(text.size()) + " bytes";
  } else if (kind == 7) {
    std::string text = joinLines(lines), junk;
    for (size_t i = 0, n = 1 + f.below(16); i < n; ++i) junk += static_cast<char>(f.below(256));
    junk += "\xff\xfe";  // never valid UTF-8: the file is malformed wherever the junk lands
    text.insert(f.below(text.size()), junk);
    c.file_text = text, c.what = "binary junk", c.malformed = true;
  } else if (kind == 8) {
    // A matrix row one entry short, or a table array block twice (duplicate parameter, variable
    // or constraint); else a key's value replaced by a huge string.
    std::vector<size_t> rows, blocks;
    for (size_t i = 0; i < lines.size(); ++i) {
      if (lines[i].find("[[") != std::string::npos && lines[i].find(" = [[") != std::string::npos) rows.push_back(i);
      if (lines[i].rfind("[[", 0) == 0) blocks.push_back(i);
    }
    if (!rows.empty() && f.chance(0.5)) {
      std::string& l = lines[rows[f.below(rows.size())]];
      const auto cut = l.rfind(", ");
      l = l.substr(0, cut) + "]]";
      c.what = "matrix with a short row", c.malformed = true;
    } else if (!blocks.empty()) {
      const size_t b = blocks[f.below(blocks.size())];
      size_t e = b + 1;
      while (e < lines.size() && lines[e].rfind("[", 0) != 0) ++e;
      std::vector<std::string> block(lines.begin() + static_cast<long>(b), lines.begin() + static_cast<long>(e));
      lines.insert(lines.end(), block.begin(), block.end());
      c.what = "duplicated " + lines[b], c.malformed = true;
    } else {
      lines[key] = name + " = \"" + f.hugeString() + "\"";
      c.what = name + " = huge string", c.malformed = true;
    }
  } else if (kind == 9) {
    c.file_text = f.chance(0.5) ? std::string() : std::string("\x00\x01\x02", 3);
    c.what = "empty or binary file";
    c.malformed = !c.file_text.empty() || seed.kind != "analyze";  // an empty config is the defaults
    if (c.file_text.empty()) c.file_text = "\n";  // an empty file, written
  } else if (kind == 10) {
    lines.insert(lines.begin() + static_cast<long>(key), "[" + f.pick(std::vector<std::string>{"mimo", "sim", "base", "bogus"}) + "]");
    c.what = "table header before " + name;  // may move keys into a table that accepts them
  } else {
    c.what = "unchanged";
  }
  if (c.file_text.empty()) c.file_text = joinLines(lines);
  if (seed.kind == "analyze") {
    c.args = {"analyze", "--json", "--config", "{FILE}"};
    if (f.chance(0.2)) c.args.push_back("--out=res");
    c.json = true;
  } else if (seed.kind == "sweep") {
    c.args = {"sweep", "{FILE}", "-j", "1", "--out", "out.csv"};
    if (f.chance(0.2)) c.args.push_back("--plots=maps");
  } else {
    c.args = {"tune", "{FILE}", "--json", "-j", "1"};
    c.json = true;
  }
  c.what = seed.name + ": " + c.what;
  return c;
}

// ------------------------------------------------------------------------------------ the tests

uint64_t runSeed() {
  static const uint64_t seed = [] {
    const char* s = std::getenv("VMC_FUZZ_SEED");
    return s ? std::strtoull(s, nullptr, 10) : 20261216ULL;
  }();
  return seed;
}

fs::path scratchRoot(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("vmc_fuzz_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void runCases(const std::string& name, const std::vector<FuzzCase>& cases) {
  std::cout << "[fuzz] " << name << ": " << cases.size() << " inputs, seed " << runSeed()
            << " (replay: VMC_FUZZ_SEED=" << runSeed() << ")" << std::endl;
  const fs::path root = scratchRoot(name);
  int malformed = 0, failures = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    malformed += cases[i].malformed;
    const std::string problem = check(cases[i], root, i);
    if (!problem.empty()) {
      ++failures;
      ADD_FAILURE() << "case " << i << " (seed " << runSeed() << "): " << problem;
    }
  }
  std::cout << "[fuzz] " << name << ": " << malformed << " of " << cases.size() << " built malformed, " << failures
            << " failed" << std::endl;
  if (failures == 0) fs::remove_all(root);
}

TEST(Fuzz, Flags) {
  Fuzzer f(runSeed());
  std::vector<FuzzCase> cases;
  for (int i = 0; i < 260; ++i) cases.push_back(flagCase(f));
  runCases("flags", cases);
}

/// Each corpus kind its own test, so that ctest runs them side by side.
void fuzzCorpus(const std::string& kind, int count, uint64_t stream) {
  std::vector<Seed> seeds;
  for (const Seed& s : corpus())
    if (s.kind == kind) seeds.push_back(s);
  ASSERT_FALSE(seeds.empty()) << "no corpus seeds of kind " << kind;
  Fuzzer f(runSeed() * 1000003ULL + stream);
  std::vector<FuzzCase> cases;
  for (int i = 0; i < count; ++i) cases.push_back(tomlCase(f, seeds[static_cast<size_t>(i) % seeds.size()]));
  runCases(kind, cases);
}

TEST(Fuzz, AnalyzeConfigs) { fuzzCorpus("analyze", 120, 1); }
TEST(Fuzz, SweepSpecs) { fuzzCorpus("sweep", 90, 2); }
TEST(Fuzz, TuneSpecs) { fuzzCorpus("tune", 60, 3); }

}  // namespace
