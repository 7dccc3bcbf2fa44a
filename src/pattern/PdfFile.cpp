#include "pattern/PdfFile.h"

#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include <zlib.h>

namespace plush {
namespace {

// The stream compressed with zlib at its best level: the same bytes for
// the same content on every machine.
std::string deflated(const std::string& content) {
  uLongf size = compressBound(static_cast<uLong>(content.size()));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(content.data()),
                static_cast<uLong>(content.size()), Z_BEST_COMPRESSION) != Z_OK)
    throw std::runtime_error("PDF: zlib could not compress a page");
  out.resize(size);
  return out;
}


std::uint32_t bigEndian(const std::string& s, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

std::string fixed(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.3f", x);
  return buffer;
}

}  // namespace

std::string pdfString(const std::string& s) {
  std::string out = "(";
  for (unsigned char ch : s) {
    if (ch == '(' || ch == ')' || ch == '\\') {
      out += '\\';
      out += static_cast<char>(ch);
    } else if (ch < 32 || ch > 126) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\%03o", ch);
      out += buffer;
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out + ")";
}

namespace {

// Decodes the UTF-8 sequence at s[k], advancing k; -1 (k + 1) when there is none.
long decodeUtf8(const std::string& s, std::size_t& k) {
  const unsigned char c = s[k];
  const int length = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  if (length == 0 || k + length > s.size()) return ++k, -1;
  long code = length == 1 ? c : c & (0x7f >> length);
  for (int i = 1; i < length; ++i) {
    const unsigned char d = s[k + i];
    if ((d >> 6) != 2) return ++k, -1;
    code = (code << 6) | (d & 0x3f);
  }
  k += length;
  return code;
}

}  // namespace

std::string winAnsi(const std::string& utf8) {
  // WinAnsi's 0x80..0x9f that are not Latin-1 (Adobe's table).
  static const std::pair<long, char> kExtra[] = {
      {0x20ac, '\x80'}, {0x201a, '\x82'}, {0x0192, '\x83'}, {0x201e, '\x84'}, {0x2026, '\x85'}, {0x2020, '\x86'},
      {0x2021, '\x87'}, {0x02c6, '\x88'}, {0x2030, '\x89'}, {0x0160, '\x8a'}, {0x2039, '\x8b'}, {0x0152, '\x8c'},
      {0x017d, '\x8e'}, {0x2018, '\x91'}, {0x2019, '\x92'}, {0x201c, '\x93'}, {0x201d, '\x94'}, {0x2022, '\x95'},
      {0x2013, '\x96'}, {0x2014, '\x97'}, {0x02dc, '\x98'}, {0x2122, '\x99'}, {0x0161, '\x9a'}, {0x203a, '\x9b'},
      {0x0153, '\x9c'}, {0x017e, '\x9e'}, {0x0178, '\x9f'}};
  std::string out;
  for (std::size_t k = 0; k < utf8.size();) {
    const std::size_t at = k;
    const long code = decodeUtf8(utf8, k);
    if (code < 0) {
      out += utf8[at];  // not UTF-8: a WinAnsi byte already
    } else if (code < 0x80 || (code >= 0xa0 && code <= 0xff)) {
      out += static_cast<char>(code);
    } else {
      char byte = '?';
      for (const auto& [from, to] : kExtra)
        if (from == code) byte = to;
      out += byte;
    }
  }
  return out;
}

std::string pdfTextString(const std::string& utf8) {
  std::string out = "<FEFF";
  char buffer[16];
  auto unit = [&](long u) {
    std::snprintf(buffer, sizeof buffer, "%04lX", u);
    out += buffer;
  };
  for (std::size_t k = 0; k < utf8.size();) {
    long code = decodeUtf8(utf8, k);
    if (code < 0) code = 0xfffd;
    if (code >= 0x10000) {
      code -= 0x10000;
      unit(0xd800 + (code >> 10));
      unit(0xdc00 + (code & 0x3ff));
    } else {
      unit(code);
    }
  }
  return out + ">";
}

PdfFile::PdfFile(double pageWidthPt, double pageHeightPt) : width_(pageWidthPt), height_(pageHeightPt) {}

std::string PdfFile::addPng(const std::string& png) {
  static const std::string signature = "\x89PNG\r\n\x1a\n";
  if (png.compare(0, signature.size(), signature) != 0) throw std::invalid_argument("addPng: not a PNG");
  Image image{0, 0, {}};
  for (std::size_t at = signature.size(); at + 12 <= png.size();) {
    const std::uint32_t length = bigEndian(png, at);
    const std::string type = png.substr(at + 4, 4);
    if (at + 12 + length > png.size()) throw std::invalid_argument("addPng: truncated PNG");
    if (type == "IHDR") {
      image.width = static_cast<int>(bigEndian(png, at + 8));
      image.height = static_cast<int>(bigEndian(png, at + 12));
      const int depth = static_cast<unsigned char>(png[at + 16]), colour = static_cast<unsigned char>(png[at + 17]);
      const int interlace = static_cast<unsigned char>(png[at + 20]);
      if (depth != 8 || colour != 2 || interlace != 0)
        throw std::invalid_argument("addPng: only 8-bit RGB, non-interlaced PNGs are embedded");
    } else if (type == "IDAT") {
      image.data += png.substr(at + 8, length);
    }
    at += 12 + length;
  }
  if (image.width <= 0 || image.data.empty()) throw std::invalid_argument("addPng: no image data");
  images_.push_back(std::move(image));
  return "/Im" + std::to_string(images_.size() - 1);
}

void PdfFile::addPage(const std::string& content) { contents_.push_back(content); }

std::string PdfFile::bytes(const std::string& title) const {
  std::string pdf = "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";  // the binary comment tells transfer tools it is binary
  std::vector<std::size_t> offsets;
  auto object = [&](const std::string& body) {
    offsets.push_back(pdf.size());
    pdf += std::to_string(offsets.size()) + " 0 obj\n" + body + "\nendobj\n";
  };
  // Objects: 1 catalog, 2 pages, 3 font, 4 info, then a page and its content
  // per page, then one object per image.
  const int n = static_cast<int>(contents_.size());
  const int firstImage = 5 + 2 * n;
  std::string kids, xobjects;
  for (int k = 0; k < n; ++k) kids += (k ? " " : "") + std::to_string(5 + 2 * k) + " 0 R";
  for (std::size_t i = 0; i < images_.size(); ++i)
    xobjects += "/Im" + std::to_string(i) + " " + std::to_string(firstImage + static_cast<int>(i)) + " 0 R ";
  // Print at actual size: a 1:1 pattern scaled to fit the paper is wrong.
  object("<< /Type /Catalog /Pages 2 0 R /ViewerPreferences << /PrintScaling /None >> >>");
  object("<< /Type /Pages /Kids [" + kids + "] /Count " + std::to_string(n) + " >>");
  object("<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding /WinAnsiEncoding >>");
  object("<< /Title " + pdfTextString(title) + " /Producer (PlushLab) >>");
  const std::string box = "[0 0 " + fixed(width_) + " " + fixed(height_) + "]";
  const std::string resources =
      "<< /Font << /F1 3 0 R >>" + (xobjects.empty() ? std::string() : " /XObject << " + xobjects + ">>") + " >>";
  for (int k = 0; k < n; ++k) {
    object("<< /Type /Page /Parent 2 0 R /MediaBox " + box + " /Resources " + resources + " /Contents " +
           std::to_string(6 + 2 * k) + " 0 R >>");
    const std::string stream = deflated(contents_[k]);
    object("<< /Length " + std::to_string(stream.size()) + " /Filter /FlateDecode >>\nstream\n" + stream + "\nendstream");
  }
  for (const Image& image : images_) {
    const std::string w = std::to_string(image.width), h = std::to_string(image.height);
    object("<< /Type /XObject /Subtype /Image /Width " + w + " /Height " + h +
           " /ColorSpace /DeviceRGB /BitsPerComponent 8 /Filter /FlateDecode /DecodeParms << /Predictor 15 /Colors 3 "
           "/BitsPerComponent 8 /Columns " + w + " >> /Length " + std::to_string(image.data.size()) + " >>\nstream\n" +
           image.data + "\nendstream");
  }
  const std::size_t xref = pdf.size();
  pdf += "xref\n0 " + std::to_string(offsets.size() + 1) + "\n0000000000 65535 f \n";
  for (std::size_t offset : offsets) {
    char entry[32];
    std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", offset);
    pdf += entry;
  }
  pdf += "trailer\n<< /Size " + std::to_string(offsets.size() + 1) + " /Root 1 0 R /Info 4 0 R >>\nstartxref\n" +
         std::to_string(xref) + "\n%%EOF\n";
  return pdf;
}

}  // namespace plush
