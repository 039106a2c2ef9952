// A standalone main for the Ouster fuzz targets (ouster_fuzz.h) without
// libFuzzer: runs the target's seeds, then deterministic mutations of them
// (fuzz_mutate.h) until --mutations or --seconds runs out. An input that
// crashes, hangs past 10 s or throws is written to --save-crash and the driver
// fails. ctest runs it as fuzz_ouster_packets_short and fuzz_ouster_pcap_short.
//
//   ouster_*_fuzz_driver [--seconds S] [--mutations N] [--seed N] [--save-crash FILE]
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "tests/fuzz/fuzz_mutate.h"
#include "tests/fuzz/ouster_fuzz.h"

namespace {

const char* volatile g_input = nullptr;
volatile std::size_t g_input_size = 0;
char g_crash_path[4096] = "ouster_fuzz_crash.bin";

void save_input(const char* why) {
  const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    if (g_input != nullptr) [[maybe_unused]]
      const ssize_t ignored = ::write(fd, g_input, g_input_size);
    ::close(fd);
  }
  const char* parts[] = {"ouster_fuzz_driver: ", why, "; the input is in ", g_crash_path, "\n"};
  for (const char* part : parts)
    [[maybe_unused]] const ssize_t ignored = ::write(2, part, std::strlen(part));
}

void on_fatal_signal(int signal_number) {
  save_input(signal_number == SIGALRM ? "an input ran past 10 s (a hang?)"
                                      : "an input crashed the target");
  ::signal(signal_number == SIGALRM ? SIGABRT : signal_number, SIG_DFL);
  ::raise(signal_number == SIGALRM ? SIGABRT : signal_number);
}

bool run_one(const std::string& input) {
  g_input = input.data();
  g_input_size = input.size();
  ::alarm(10);
  try {
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  } catch (const std::exception& error) {
    ::alarm(0);
    save_input("an input threw");
    std::cerr << "ouster_fuzz_driver: the exception: " << error.what() << "\n";
    return false;
  }
  ::alarm(0);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 20.0;
  std::uint64_t max_mutations = 1'000'000, seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--seconds") {
      seconds = std::atof(argv[i + 1]);
    } else if (arg == "--mutations") {
      max_mutations = std::strtoull(argv[i + 1], nullptr, 10);
    } else if (arg == "--seed") {
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    } else if (arg == "--save-crash" && std::strlen(argv[i + 1]) < sizeof g_crash_path) {
      std::strcpy(g_crash_path, argv[i + 1]);
    } else {
      std::cerr << "usage: " << argv[0]
                << " [--seconds S] [--mutations N] [--seed N] [--save-crash FILE]\n";
      return 2;
    }
  }
  for (const int s : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGALRM})
    ::signal(s, on_fatal_signal);
  const std::vector<std::string> seeds = flisp::fuzz::ouster_fuzz_seeds();
  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  for (const std::string& input : seeds) {
    if (!run_one(input)) return 1;
  }
  flisp::fuzz::Random random(seed);
  std::uint64_t mutations = 0;
  for (; mutations < max_mutations && elapsed_s() < seconds; ++mutations) {
    const std::string& base = seeds[random.below(seeds.size())];
    const std::string& other = seeds[random.below(seeds.size())];
    if (!run_one(flisp::fuzz::mutate(base, other, random))) return 1;
  }
  std::cout << argv[0] << ": " << seeds.size() << " seeds and " << mutations << " mutations (seed "
            << seed << ") in " << elapsed_s() << " s; no crash\n";
  return 0;
}
