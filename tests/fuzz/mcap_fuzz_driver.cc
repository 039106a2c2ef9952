// A standalone main for the MCAP fuzz target (mcap_fuzz.cc) without libFuzzer:
// every file of the seed corpus, then deterministic mutations of them
// (fuzz_mutate.h) until --mutations or --seconds runs out. An input that
// crashes, hangs past --timeout or throws anything but a McapError is written
// to --save-crash and the driver fails. ctest runs it as fuzz_mcap_short.
//
//   mcap_fuzz_driver [--seconds S] [--mutations N] [--seed N] [--timeout S]
//                    [--save-crash FILE] CORPUS_DIR
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_mutate.h"
#include "tests/fuzz/mcap_fuzz.h"

namespace {

const char* volatile g_input = nullptr;
volatile std::size_t g_input_size = 0;
char g_crash_path[4096] = "mcap_fuzz_crash.mcap";

void save_input_async(const char* why) {
  const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    if (g_input != nullptr) {
      [[maybe_unused]] const ssize_t ignored = ::write(fd, g_input, g_input_size);
    }
    ::close(fd);
  }
  const char* parts[] = {"mcap_fuzz_driver: ", why, "; the input is in ", g_crash_path, "\n"};
  for (const char* part : parts) {
    [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, part, std::strlen(part));
  }
}

void on_fatal_signal(int signal_number) {
  save_input_async(signal_number == SIGALRM ? "an input ran past --timeout (a hang?)" : "an input crashed the target");
  ::signal(signal_number == SIGALRM ? SIGABRT : signal_number, SIG_DFL);
  ::raise(signal_number == SIGALRM ? SIGABRT : signal_number);
}

std::vector<std::string> read_corpus(const std::string& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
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

}  // namespace

int main(int argc, char** argv) {
  double seconds = 20.0;
  std::uint64_t mutations = 1'000'000, seed = 1;
  unsigned timeout_s = 10;
  std::string corpus_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--seconds" && has_value) seconds = std::atof(argv[++i]);
    else if (arg == "--mutations" && has_value) mutations = std::strtoull(argv[++i], nullptr, 10);
    else if (arg == "--seed" && has_value) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (arg == "--timeout" && has_value) timeout_s = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    else if (arg == "--save-crash" && has_value && std::strlen(argv[i + 1]) < sizeof g_crash_path) std::strcpy(g_crash_path, argv[++i]);
    else if (!arg.empty() && arg[0] != '-' && corpus_dir.empty()) corpus_dir = arg;
    else {
      std::cerr << "usage: mcap_fuzz_driver [--seconds S] [--mutations N] [--seed N] [--timeout S]\n"
                   "                        [--save-crash FILE] CORPUS_DIR\n";
      return 2;
    }
  }
  if (corpus_dir.empty()) return 2;
  for (const int s : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGALRM}) ::signal(s, on_fatal_signal);
  const std::vector<std::string> corpus = read_corpus(corpus_dir);
  if (corpus.empty()) {
    std::cerr << "mcap_fuzz_driver: no corpus files in " << corpus_dir << "\n";
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::uint64_t runs = 0, outcomes[3] = {0, 0, 0};
  auto run_one = [&](const std::string& input) {
    g_input = input.data();
    g_input_size = input.size();
    ::alarm(timeout_s);
    try {
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    } catch (const std::exception& error) {
      ::alarm(0);
      save_input_async("an input threw something other than a McapError");
      std::cerr << "mcap_fuzz_driver: the exception: " << error.what() << "\n";
      return false;
    }
    ::alarm(0);
    ++runs;
    ++outcomes[static_cast<int>(flisp::fuzz::last_mcap_fuzz_outcome)];
    return true;
  };
  for (const std::string& input : corpus) {
    if (!run_one(input)) return 1;
  }
  flisp::fuzz::Random random(seed);
  std::uint64_t done = 0;
  for (; done < mutations && elapsed_s() < seconds; ++done) {
    const std::string& base = corpus[random.below(corpus.size())];
    const std::string& other = corpus[random.below(corpus.size())];
    if (!run_one(flisp::fuzz::mutate(base, other, random))) return 1;
  }
  std::cout << "mcap_fuzz_driver: " << runs << " inputs (" << corpus.size() << " corpus files, " << done
            << " mutations, seed " << seed << ") in " << elapsed_s() << " s: " << outcomes[0]
            << " rejected at open, " << outcomes[1] << " refused later, " << outcomes[2] << " read whole; no crash\n";
  return 0;
}
