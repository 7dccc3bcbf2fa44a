// PdfFile: the skeleton of a PDF 1.4 file written by hand: pages of one size
// with content streams, Helvetica (WinAnsiEncoding) as /F1, and PNG images
// embedded as they are (their zlib data with PNG predictors is what PDF's
// FlateDecode reads, so nothing is decoded). Same input, same bytes.
#pragma once

#include <string>
#include <vector>

namespace plush {

class PdfFile {
 public:
  PdfFile(double pageWidthPt, double pageHeightPt);

  /// Adds an 8-bit RGB, non-interlaced PNG (as VTK's PNG writer makes them);
  /// returns its name for content streams ("/Im0", "/Im1", ...). Throws
  /// std::invalid_argument for any other PNG.
  std::string addPng(const std::string& pngBytes);

  /// A page with this content stream; it may draw every image added so far.
  void addPage(const std::string& content);

  int pages() const { return static_cast<int>(contents_.size()); }

  /// The whole file: catalog, page tree, font, info, pages, images, xref, trailer.
  std::string bytes(const std::string& title) const;

 private:
  struct Image {
    int width, height;
    std::string data;  // the PNG's IDAT chunks, concatenated
  };
  double width_, height_;
  std::vector<std::string> contents_;
  std::vector<Image> images_;
};

/// A PDF literal string: ( ) \ escaped, bytes outside ASCII as octal.
std::string pdfString(const std::string& text);

/// UTF-8 text in the WinAnsiEncoding of the sheets' Helvetica: Latin-1 and
/// the few other characters it has (em dash, euro, quotes) as their byte,
/// any other character as '?'. A byte that starts no UTF-8 sequence is
/// kept (the sheets write their em dash as WinAnsi's 0x97).
std::string winAnsi(const std::string& utf8);

/// A PDF text string (the document information's title): UTF-16BE with a
/// byte order mark, as hex, so that any name shows in a viewer.
std::string pdfTextString(const std::string& utf8);

}  // namespace plush
