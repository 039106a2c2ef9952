// A standalone main for the ROS bag fuzz target (bag_fuzz.cc) without
// libFuzzer: runs every bag of the seed corpus, then deterministic mutations
// of them (fuzz_mutate.h's, plus u32 lengths and counts replaced by edge
// values, what a bag reader trusts most) until --mutations or --seconds runs
// out. An input that crashes, hangs past --timeout or throws is written to
// --save-crash and the driver fails. ctest runs it as fuzz_bag_short.
//
//   bag_fuzz_driver [--seconds S] [--mutations N] [--seed N] [--timeout S]
//                   [--save-crash FILE] CORPUS_DIR_OR_FILE...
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
#include <vector>

#include "tests/fuzz/bag_fuzz.h"
#include "tests/fuzz/fuzz_mutate.h"

namespace {

struct Options {
  double seconds = 20.0;
  std::uint64_t mutations = 1'000'000;
  std::uint64_t seed = 1;
  unsigned timeout_s = 10;
  std::string crash_file = "bag_fuzz_crash.bag";
  std::vector<std::string> corpus;
};

const char* volatile g_input = nullptr;
volatile std::size_t g_input_size = 0;
char g_crash_path[4096];

void save_input_async(const char* why) {
  const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    if (g_input != nullptr) {
      [[maybe_unused]] const ssize_t ignored = ::write(fd, g_input, g_input_size);
    }
    ::close(fd);
  }
  const char* parts[] = {"bag_fuzz_driver: ", why, "; the input is in ", g_crash_path, "\n"};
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

bool parse_args(int argc, char** argv, Options& options) {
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
  return !options.corpus.empty() && options.crash_file.size() < sizeof g_crash_path;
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
  std::sort(files.begin(), files.end());
  std::vector<std::string> inputs;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    inputs.push_back(bytes.str());
  }
  return inputs;
}

// Overwrites the u32 at a random offset (a length, count, size or offset field
// when it lands on one) with an edge value or a neighbour of what is there.
void edit_u32(std::string& input, flisp::fuzz::Random& random) {
  if (input.size() < 4) return;
  const std::size_t at = random.below(input.size() - 3);
  uint32_t value = 0;
  std::memcpy(&value, input.data() + at, 4);
  static const uint32_t kEdges[] = {0, 1, 2, 4, 7, 8, 12, 255, 4096, 65535, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF};
  switch (random.below(3)) {
    case 0: value = kEdges[random.below(std::size(kEdges))]; break;
    case 1: value += static_cast<uint32_t>(random.below(9)) - 4; break;
    default: value = static_cast<uint32_t>(input.size() - random.below(64)); break;
  }
  std::memcpy(input.data() + at, &value, 4);
}

struct Stats {
  std::uint64_t runs = 0;
  std::uint64_t outcomes[3] = {0, 0, 0};
  double slowest_ms = 0.0;
};

bool run_one(const std::string& input, unsigned timeout_s, Stats& stats) {
  g_input = input.data();
  g_input_size = input.size();
  const auto start = std::chrono::steady_clock::now();
  ::alarm(timeout_s);
  try {
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  } catch (const std::exception& error) {
    ::alarm(0);
    save_input_async("an input threw");
    std::cerr << "bag_fuzz_driver: the exception: " << error.what() << "\n";
    return false;
  }
  ::alarm(0);
  const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
  stats.slowest_ms = std::max(stats.slowest_ms, took.count());
  ++stats.runs;
  ++stats.outcomes[static_cast<int>(flisp::fuzz::last_bag_fuzz_outcome)];
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parse_args(argc, argv, options)) {
    std::cerr << "usage: bag_fuzz_driver [--seconds S] [--mutations N] [--seed N] [--timeout S]\n"
                 "                       [--save-crash FILE] CORPUS_DIR_OR_FILE...\n";
    return 2;
  }
  std::strcpy(g_crash_path, options.crash_file.c_str());
  for (const int signal_number : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGALRM}) {
    ::signal(signal_number, on_fatal_signal);
  }
  const std::vector<std::string> corpus = read_corpus(options.corpus);
  if (corpus.empty()) {
    std::cerr << "bag_fuzz_driver: no corpus files\n";
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  Stats stats;
  for (const std::string& input : corpus) {
    if (!run_one(input, options.timeout_s, stats)) return 1;
  }
  flisp::fuzz::Random random(options.seed);
  std::uint64_t mutations = 0;
  for (; mutations < options.mutations && elapsed_s() < options.seconds; ++mutations) {
    const std::string& base = corpus[random.below(corpus.size())];
    const std::string& other = corpus[random.below(corpus.size())];
    std::string input = random.below(2) == 0 ? flisp::fuzz::mutate(base, other, random) : base;
    for (std::size_t edits = random.below(3) + (input == base ? 1 : 0); edits > 0; --edits) edit_u32(input, random);
    if (!run_one(input, options.timeout_s, stats)) return 1;
  }
  std::cout << "bag_fuzz_driver: " << stats.runs << " inputs (" << corpus.size() << " corpus files, " << mutations
            << " mutations, seed " << options.seed << ") in " << elapsed_s() << " s: " << stats.outcomes[0]
            << " rejected on opening, " << stats.outcomes[1] << " opened with a bad message or nothing to import, "
            << stats.outcomes[2] << " imported; slowest input " << stats.slowest_ms << " ms; no crash\n";
  return 0;
}
