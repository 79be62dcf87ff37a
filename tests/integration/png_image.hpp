// A PNG file as the plot tests check it: the dimensions its IHDR chunk declares (read from the
// bytes: the 8-byte PNG signature, then IHDR with the big-endian width and height) and how many
// distinct colours its pixels hold, decoded by python3's matplotlib (the plots' own dependency).
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace indisim::test {

struct PngImage {
  bool valid = false;  // the PNG signature and an IHDR chunk first
  std::uint32_t width = 0, height = 0;
  long colours = -1;  // distinct RGBA values; -1 when it could not be decoded
};

inline PngImage read_png(const std::filesystem::path& file) {
  PngImage image;
  std::ifstream in(file, std::ios::binary);
  unsigned char head[24] = {};
  if (!in.read(reinterpret_cast<char*>(head), sizeof head)) return image;
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  image.valid =
      std::equal(signature, signature + 8, head) && std::string(head + 12, head + 16) == "IHDR";
  auto big_endian = [&](int at) {
    return static_cast<std::uint32_t>(head[at]) << 24 |
           static_cast<std::uint32_t>(head[at + 1]) << 16 |
           static_cast<std::uint32_t>(head[at + 2]) << 8 | head[at + 3];
  };
  image.width = big_endian(16);
  image.height = big_endian(20);
  const std::string command =
      "/usr/bin/python3 -c 'import sys, numpy, matplotlib.image as m; a = m.imread(sys.argv[1]); "
      "print(len(numpy.unique(a.reshape(-1, a.shape[-1]), axis=0)))' '" +
      file.string() + "' 2>/dev/null";
  if (FILE* pipe = popen(command.c_str(), "r")) {
    if (std::fscanf(pipe, "%ld", &image.colours) != 1) image.colours = -1;
    pclose(pipe);
  }
  return image;
}

}  // namespace indisim::test
