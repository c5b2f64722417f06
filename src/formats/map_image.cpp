// Map image reading (see map_image.h).
#include "formats/map_image.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <vector>

#include "common/error.h"

namespace asip {
namespace {

// Width, height and decoded bytes per pixel read from an image header.
struct Header {
  double width = 0, height = 0, bytes_per_pixel = 1;
};

uint32_t BigEndian32(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<uint8_t>(s[at + i]);
  return v;
}

int32_t LittleEndian32(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i)
    v |= static_cast<uint32_t>(static_cast<uint8_t>(s[at + i])) << (8 * i);
  return static_cast<int32_t>(v);
}

// PNM: "P1".."P6", then width, height (and maxval but for bitmaps), separated by white space
// and "#" comments. Empty when the header is cut short or not numeric.
std::optional<Header> PnmHeader(const std::string& s) {
  std::vector<double> fields;
  const size_t want = (s[1] == '1' || s[1] == '4') ? 2 : 3;
  size_t i = 2;
  while (fields.size() < want && i < s.size()) {
    const char c = s[i];
    if (c == '#') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      double v = 0;
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])))
        v = 10 * v + (s[i++] - '0');
      fields.push_back(v);
    } else {
      return std::nullopt;
    }
  }
  if (fields.size() < want) return std::nullopt;
  const bool colour = s[1] == '3' || s[1] == '6';
  const double sample = want == 3 && fields[2] > 255 ? 2 : 1;
  return Header{fields[0], fields[1], (colour ? 3 : 1) * sample};
}

// The header of a PNM, PNG or BMP file from its first bytes; empty for other formats. A
// header cut short gives zero sizes (the decoder then says what is wrong).
std::optional<Header> ReadHeader(const std::string& s) {
  if (s.size() >= 2 && s[0] == 'P' && s[1] >= '1' && s[1] <= '6') {
    return PnmHeader(s).value_or(Header{});
  }
  if (s.rfind("\x89PNG\r\n\x1a\n", 0) == 0) {
    if (s.size() < 26) return Header{};
    // IHDR: width, height (big-endian), bit depth, colour type.
    const int depth = static_cast<uint8_t>(s[24]), type = static_cast<uint8_t>(s[25]);
    const double channels = type == 0 ? 1 : type == 4 ? 2 : type == 2 ? 3 : 4;
    return Header{static_cast<double>(BigEndian32(s, 16)), static_cast<double>(BigEndian32(s, 20)),
                  channels * (depth == 16 ? 2 : 1)};
  }
  if (s.rfind("BM", 0) == 0) {
    if (s.size() < 26) return Header{};
    return Header{std::abs(static_cast<double>(LittleEndian32(s, 18))),
                  std::abs(static_cast<double>(LittleEndian32(s, 22))), 4};
  }
  return std::nullopt;
}

// File descriptor 2 goes into an anonymous temporary file while this lives; Text() gives what
// was written there.
class StderrCapture {
 public:
  StderrCapture() {
    std::cerr.flush();
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = file_ ? dup(2) : -1;
    if (saved_ >= 0) dup2(fileno(file_), 2);
  }
  ~StderrCapture() {
    Restore();
    if (file_) std::fclose(file_);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  std::string Text() {
    Restore();
    std::string text;
    if (!file_) return text;
    std::rewind(file_);
    char buf[4096];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, file_)) > 0;) text.append(buf, n);
    return text;
  }

 private:
  void Restore() {
    if (saved_ < 0) return;
    std::cerr.flush();
    std::fflush(stderr);
    dup2(saved_, 2);
    close(saved_);
    saved_ = -1;
  }
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

// The reason in an OpenCV error text, e.g. "... error: (-2:Unspecified error) Unexpected end
// of input stream in function 'readBlock'" -> "Unexpected end of input stream".
std::string ReasonOf(const std::string& text) {
  const size_t at = text.find("error: (");
  const size_t from = at == std::string::npos ? at : text.find(") ", at);
  if (from == std::string::npos) return "";
  const size_t to = text.find(" in function", from);
  return Printable(text.substr(from + 2, to == std::string::npos ? to : to - from - 2), 200);
}

}  // namespace

cv::Mat ReadMapImage(const std::string& path, const std::string& shown) {
  std::string head(64, '\0');
  {
    std::ifstream in(path, std::ios::binary);
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  }
  const std::optional<Header> h = ReadHeader(head);
  if (!h) throw InputError(fmt::format("{}: not a PGM, PNG or BMP image", shown));
  if (h->width * h->height > kMaxMapPixels ||
      h->width * h->height * h->bytes_per_pixel > kMaxMapImageBytes) {
    throw InputError(fmt::format(
        "{}: {:.0f} x {:.0f} pixels exceeds the limit of {:.0e} pixels and {:.0f} MB decoded",
        shown, h->width, h->height, kMaxMapPixels, kMaxMapImageBytes / 1e6));
  }
  cv::Mat img;
  std::string said;
  {
    StderrCapture capture;
    try {
      img = cv::imread(path, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
      std::cerr << "error: (" << e.code << ") " << e.err << "\n";
    }
    said = capture.Text();
  }
  if (img.empty()) {
    const std::string reason = ReasonOf(said);
    throw InputError(fmt::format("{}: not an image OpenCV can read{}", shown,
                                 reason.empty() ? "" : ": " + reason));
  }
  return img;
}

}  // namespace asip
