// The standalone main of every fuzz target (fuzz_target.h) without libFuzzer:
// runs the target's seeds made in code and every file of the corpus, then
// deterministic mutations of them (fuzz_mutate.h) until --mutations or
// --seconds runs out. An input that crashes, hangs past --timeout or throws is
// written to --save-crash and the driver fails. ctest runs it as
// fuzz_pcd_short, fuzz_ouster_packets_short, fuzz_ouster_pcap_short,
// fuzz_bag_short and fuzz_mcap_short (tests/fuzz/CMakeLists.txt, *.cmake).
//
//   *_fuzz_driver [--seconds S] [--mutations N] [--seed N] [--timeout S]
//                 [--save-crash FILE] [CORPUS_DIR_OR_FILE...]
// (the corpus is optional for a target with seeds made in code: the Ouster ones)
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/fuzz/fuzz_mutate.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

using flisp::fuzz::FuzzTarget;

struct Options {
  double seconds = 20.0;
  std::uint64_t mutations = 1'000'000;
  std::uint64_t seed = 1;
  unsigned timeout_s = 10;
  std::string crash_file;
  std::vector<std::string> corpus;
};

// What the signal handler writes out: the input being run, and where.
const char* g_name = "fuzz_driver";
const char* volatile g_input = nullptr;
volatile std::size_t g_input_size = 0;
char g_crash_path[4096];

// Async-signal-safe: open/write/close only.
void save_input_async(const char* why) {
  const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    if (g_input != nullptr) {
      [[maybe_unused]] const ssize_t ignored = ::write(fd, g_input, g_input_size);
    }
    ::close(fd);
  }
  const char* parts[] = {g_name, ": ", why, "; the input is in ", g_crash_path, "\n"};
  for (const char* part : parts) {
    [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, part, std::strlen(part));
  }
}

void on_fatal_signal(int signal_number) {
  save_input_async(signal_number == SIGALRM ? "an input ran past --timeout (a hang?)"
                                            : "an input crashed the target");
  ::signal(signal_number == SIGALRM ? SIGABRT : signal_number, SIG_DFL);
  ::raise(signal_number == SIGALRM ? SIGABRT : signal_number);
}

bool parse_args(int argc, char** argv, const FuzzTarget& target, Options& options) {
  options.crash_file = target.crash_file;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--seconds" && has_value) {
      options.seconds = std::atof(argv[++i]);
    } else if (arg == "--mutations" && has_value) {
      options.mutations = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--seed" && has_value) {
      options.seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--timeout" && has_value) {
      options.timeout_s = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    } else if (arg == "--save-crash" && has_value) {
      options.crash_file = argv[++i];
    } else if (!arg.empty() && arg[0] != '-') {
      options.corpus.push_back(arg);
    } else {
      return false;
    }
  }
  return (target.seeds != nullptr || !options.corpus.empty()) &&
         options.crash_file.size() < sizeof g_crash_path;
}

std::vector<std::string> read_corpus(const std::vector<std::string>& paths) {
  std::vector<std::filesystem::path> files;
  for (const std::string& path : paths) {
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::directory_iterator(path)) {
        if (entry.is_regular_file()) files.push_back(entry.path());
      }
    } else {
      files.emplace_back(path);
    }
  }
  std::sort(files.begin(), files.end());  // the same order everywhere
  std::vector<std::string> inputs;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    inputs.push_back(bytes.str());
  }
  return inputs;
}

struct Stats {
  std::uint64_t runs = 0;
  std::vector<std::uint64_t> outcomes;  // per FuzzTarget::outcomes
  double slowest_ms = 0.0;
};

// Runs one input; false when it threw (the input is saved).
bool run_one(const FuzzTarget& target, const std::string& input, unsigned timeout_s, Stats& stats) {
  g_input = input.data();
  g_input_size = input.size();
  const auto start = std::chrono::steady_clock::now();
  ::alarm(timeout_s);
  try {
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  } catch (const std::exception& error) {
    ::alarm(0);
    save_input_async("an input threw");
    std::cerr << g_name << ": the exception: " << error.what() << "\n";
    return false;
  }
  ::alarm(0);
  const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
  stats.slowest_ms = std::max(stats.slowest_ms, took.count());
  ++stats.runs;
  if (target.last_outcome != nullptr && *target.last_outcome >= 0 &&
      static_cast<std::size_t>(*target.last_outcome) < stats.outcomes.size()) {
    ++stats.outcomes[static_cast<std::size_t>(*target.last_outcome)];
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const FuzzTarget& target = flisp::fuzz::fuzz_target();
  g_name = target.name;
  Options options;
  if (!parse_args(argc, argv, target, options)) {
    std::cerr << "usage: " << target.name
              << " [--seconds S] [--mutations N] [--seed N] [--timeout S]\n"
                 "       [--save-crash FILE] "
              << (target.seeds != nullptr ? "[CORPUS_DIR_OR_FILE...]" : "CORPUS_DIR_OR_FILE...")
              << "\n";
    return 2;
  }
  std::strcpy(g_crash_path, options.crash_file.c_str());
  for (const int signal_number : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGALRM}) {
    ::signal(signal_number, on_fatal_signal);
  }
  for (const std::string& path : options.corpus) {
    if (!std::filesystem::exists(path)) {
      std::cerr << target.name << ": no corpus file or directory " << path << "\n";
      return 2;
    }
  }
  std::vector<std::string> inputs;
  if (target.seeds != nullptr) inputs = target.seeds();
  const std::size_t made_seeds = inputs.size();
  for (std::string& file : read_corpus(options.corpus)) inputs.push_back(std::move(file));
  const std::size_t corpus_files = inputs.size() - made_seeds;
  if (inputs.empty()) {
    std::cerr << target.name << ": no seeds and no corpus files\n";
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  Stats stats;
  stats.outcomes.assign(target.outcomes.size(), 0);
  for (const std::string& input : inputs) {
    if (!run_one(target, input, options.timeout_s, stats)) return 1;
  }
  flisp::fuzz::Random random(options.seed);
  std::uint64_t mutations = 0;
  for (; mutations < options.mutations && elapsed_s() < options.seconds; ++mutations) {
    const std::string& base = inputs[random.below(inputs.size())];
    const std::string& other = inputs[random.below(inputs.size())];
    const std::string input = target.mutate_u32_fields ? flisp::fuzz::mutate_u32(base, other, random)
                                                       : flisp::fuzz::mutate(base, other, random);
    if (!run_one(target, input, options.timeout_s, stats)) return 1;
  }
  std::cout << target.name << ": " << stats.runs << " inputs (";
  if (made_seeds > 0) std::cout << made_seeds << " seeds made in code, ";
  if (corpus_files > 0 || made_seeds == 0) std::cout << corpus_files << " corpus files, ";
  std::cout << mutations << " mutations, seed " << options.seed << ") in " << elapsed_s() << " s";
  for (std::size_t i = 0; i < stats.outcomes.size(); ++i) {
    std::cout << (i == 0 ? ": " : ", ") << stats.outcomes[i] << " " << target.outcomes[i];
  }
  std::cout << "; slowest input " << stats.slowest_ms << " ms; no crash\n";
  return 0;
}
