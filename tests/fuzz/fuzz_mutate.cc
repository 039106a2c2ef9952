#include "tests/fuzz/fuzz_mutate.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <utility>

namespace flisp::fuzz {

std::uint64_t Random::next() {
  state_ ^= state_ >> 12;
  state_ ^= state_ << 25;
  state_ ^= state_ >> 27;
  return state_ * 0x2545F4914F6CDD1Dull;
}

namespace {

const char* const kNumbers[] = {"0",          "1",          "2",          "3",
                                "-1",         "7",          "8",          "16",
                                "255",        "256",        "65535",      "65536",
                                "2147483647", "2147483648", "4294967295", "4294967296",
                                "1000000",    "99999999999", "18446744073709551615",
                                "1e9",        "0.5",        "nan",        "+4"};
const char* const kDataKinds[] = {"ascii", "binary", "binary_compressed", "Binary", ""};
const unsigned char kBytes[] = {0x00, 0xff, 0x7f, 0x80, '\n', ' ', '\r', '0', '9', '-', '#'};

std::size_t header_end(const std::string& s) {
  const std::size_t data = s.find("DATA");
  if (data == std::string::npos) return std::min<std::size_t>(s.size(), 512);
  const std::size_t end = s.find('\n', data);
  return end == std::string::npos ? s.size() : end + 1;
}

// Replaces one run of digits in the header by an edge value, or by a neighbour of itself.
void edit_number(std::string& s, Random& random) {
  const std::size_t end = header_end(s);
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i = 0; i < end;) {
    if (s[i] >= '0' && s[i] <= '9') {
      std::size_t j = i;
      while (j < end && s[j] >= '0' && s[j] <= '9') ++j;
      runs.emplace_back(i, j - i);
      i = j;
    } else {
      ++i;
    }
  }
  if (runs.empty()) return;
  const auto [at, length] = runs[random.below(runs.size())];
  std::string value = kNumbers[random.below(std::size(kNumbers))];
  if (random.below(3) == 0) {
    const unsigned long long old = std::strtoull(s.substr(at, length).c_str(), nullptr, 10);
    value = std::to_string(random.below(2) ? old + 1 : old * 2 + 1);
  }
  s.replace(at, length, value);
}

void edit_data_kind(std::string& s, Random& random) {
  const std::size_t data = s.find("DATA ");
  if (data == std::string::npos) return;
  std::size_t end = s.find('\n', data);
  if (end == std::string::npos) end = s.size();
  s.replace(data + 5, end - data - 5, kDataKinds[random.below(std::size(kDataKinds))]);
}

// Drops, repeats or swaps header lines.
void edit_lines(std::string& s, Random& random) {
  const std::size_t end = header_end(s);
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < end;) {
    std::size_t j = s.find('\n', i);
    j = j == std::string::npos || j >= end ? end : j + 1;
    lines.push_back(s.substr(i, j - i));
    i = j;
  }
  if (lines.empty()) return;
  const std::size_t a = random.below(lines.size());
  const std::size_t b = random.below(lines.size());
  switch (random.below(3)) {
    case 0: lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(a)); break;
    case 1: lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(a), lines[b]); break;
    default: std::swap(lines[a], lines[b]); break;
  }
  std::string header;
  for (const std::string& line : lines) header += line;
  s = header + s.substr(end);
}

// Overwrites a 32-bit value: the binary_compressed size prefix lives right after DATA.
void edit_u32(std::string& s, Random& random) {
  if (s.size() < 4) return;
  const std::size_t end = header_end(s);
  const std::size_t at = random.below(2) && end + 8 <= s.size() ? end + 4 * random.below(2)
                                                                 : random.below(s.size() - 3);
  const std::uint32_t values[] = {0, 1, 8, 0x7fffffff, 0xffffffff, 0x10000,
                                  static_cast<std::uint32_t>(random.next())};
  const std::uint32_t value = values[random.below(std::size(values))];
  std::memcpy(&s[at], &value, 4);
}

void mutate_once(std::string& s, const std::string& other, Random& random) {
  const std::size_t size = s.size();
  switch (random.below(11)) {
    case 0:
    case 1:
      if (size) s[random.below(size)] ^= static_cast<char>(1u << random.below(8));
      return;
    case 2:
      if (size) s[random.below(size)] = static_cast<char>(kBytes[random.below(std::size(kBytes))]);
      return;
    case 3: s.resize(random.below(size + 1)); return;
    case 4: {  // remove a range
      const std::size_t at = random.below(size + 1);
      s.erase(at, random.below(std::min<std::size_t>(size - at, 64) + 1));
      return;
    }
    case 5: {  // duplicate a range
      const std::size_t at = random.below(size + 1);
      s.insert(at, s.substr(at, random.below(64) + 1));
      return;
    }
    case 6:
    case 7: edit_number(s, random); return;
    case 8: edit_data_kind(s, random); return;
    case 9: edit_lines(s, random); return;
    default:
      if (random.below(2)) {
        edit_u32(s, random);
      } else {  // splice: this header, the other's data (or the reverse)
        s = s.substr(0, header_end(s)) + other.substr(std::min(header_end(other), other.size()));
      }
      return;
  }
}

// Overwrites the u32 at a random offset (a length, count, size or offset field
// when it lands on one) with an edge value or a neighbour of what is there.
void edit_u32_field(std::string& input, Random& random) {
  if (input.size() < 4) return;
  const std::size_t at = random.below(input.size() - 3);
  std::uint32_t value = 0;
  std::memcpy(&value, input.data() + at, 4);
  static const std::uint32_t kEdges[] = {0,    1,     2,          4,          7,         8, 12, 255,
                                         4096, 65535, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF};
  switch (random.below(3)) {
    case 0: value = kEdges[random.below(std::size(kEdges))]; break;
    case 1: value += static_cast<std::uint32_t>(random.below(9)) - 4; break;
    default: value = static_cast<std::uint32_t>(input.size() - random.below(64)); break;
  }
  std::memcpy(input.data() + at, &value, 4);
}

}  // namespace

std::string mutate(const std::string& input, const std::string& other, Random& random) {
  std::string s = input;
  const std::size_t count = 1 + random.below(4);
  for (std::size_t i = 0; i < count; ++i) mutate_once(s, other, random);
  return s;
}

std::string mutate_u32(const std::string& input, const std::string& other, Random& random) {
  std::string s = random.below(2) == 0 ? mutate(input, other, random) : input;
  for (std::size_t edits = random.below(3) + (s == input ? 1 : 0); edits > 0; --edits) {
    edit_u32_field(s, random);
  }
  return s;
}

}  // namespace flisp::fuzz
