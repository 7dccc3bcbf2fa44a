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
  object("<< /Title " + pdfString(title) + " /Producer (PlushLab) >>");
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
