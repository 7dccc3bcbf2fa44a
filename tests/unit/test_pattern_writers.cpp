// The PDF and DXF pattern writers, read back: the PDF's structure (xref
// offsets, page tree, page sizes), the 1:1 scale of the test square and of
// the tiles (by following the content streams' cm transforms), and the DXF's
// ASTM layers, blocks, boundaries and notches.
#include "pattern/PatternDxf.h"
#include "pattern/PatternPdf.h"
#include "TestFiles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

using namespace plush;

namespace {

constexpr double kPt = 72.0 / 25.4;

DrawPath path(DrawLayer layer, std::vector<Eigen::Vector2d> points, bool closed) {
  return {layer, points, closed};
}

DrawText label(double x, double y, double h, double angle, const std::string& text, const std::string& kind) {
  return {{x, y}, h, angle, text, kind};
}

// Two pieces on a 500 x 300 mm canvas (3 x 2 A4 tiles): P1, a 150 x 100 mm sew
// rectangle with its cut line 6 mm outside, two V notches and a grain arrow;
// P2, a triangle with no allowance (sew line only), a slit and an internal line.
PatternDrawing sampleDrawing() {
  PatternDrawing d;
  d.title = "test.off: 2 pieces, size 300 mm";
  d.widthMm = 500;
  d.heightMm = 300;
  DrawnPiece p1;
  p1.id = "P1";
  p1.paths = {path(DrawLayer::Cut, {{44, 94}, {206, 94}, {206, 206}, {44, 206}}, true),
              path(DrawLayer::Sew, {{50, 100}, {200, 100}, {200, 200}, {50, 200}}, true),
              path(DrawLayer::Notch, {{97, 94}, {100, 100}, {103, 94}}, false),
              path(DrawLayer::Notch, {{206, 147}, {200, 150}, {206, 153}}, false),
              path(DrawLayer::Grain, {{125, 115}, {125, 185}}, false),
              path(DrawLayer::Grain, {{122, 180}, {125, 185}, {128, 180}}, false)};
  p1.texts = {label(150, 160, 6, 0, "P1", "piece"), label(150, 148, 3, 0, "cut 2, one mirrored", "quantity"),
              label(125, 104, 2.5, 0, "S1", "seam"), label(196, 150, 2.5, 90, "S2", "seam"),
              label(150, 130, 2.5, 0, "fold (a) \\ b", "note")};
  p1.lo = {44, 94};
  p1.hi = {206, 206};
  DrawnPiece p2;
  p2.id = "P2";
  p2.paths = {path(DrawLayer::Sew, {{300, 10}, {450, 10}, {380, 280}}, true),
              path(DrawLayer::Notch, {{375, 10}, {375, 15}}, false),
              path(DrawLayer::Internal, {{340, 40}, {360, 60}}, false)};
  p2.texts = {label(375, 100, 6, 0, "P2", "piece"), label(375, 90, 3, 0, "cut 1", "quantity"),
              label(375, 13, 2.5, 0, "S1", "seam"), label(410, 150, 2.5, 75, "S3", "seam")};
  p2.lo = {300, 10};
  p2.hi = {450, 280};
  d.pieces = {p1, p2};
  return d;
}

std::vector<std::string> sampleSheet(int lines) {
  std::vector<std::string> sheet;
  for (int k = 1; k <= lines; ++k)
    sheet.push_back("Step " + std::to_string(k) + ": sew S1 of P1 to S1 of P2.");
  return sheet;
}

// ---- A small PDF reader: enough for what the writer produces. ----

struct Matrix {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Eigen::Vector2d apply(double x, double y) const { return {a * x + c * y + e, b * x + d * y + f}; }
};

// m then ctm: what `m cm` does to the current transform.
Matrix concat(const Matrix& m, const Matrix& t) {
  return {m.a * t.a + m.b * t.c, m.a * t.b + m.b * t.d,       m.c * t.a + m.d * t.c,
          m.c * t.b + m.d * t.d, m.e * t.a + m.f * t.c + t.e, m.e * t.b + m.f * t.d + t.f};
}

struct PageContent {
  std::vector<std::string> strings;           // every Tj operand, unescaped
  std::vector<Eigen::Vector2d> strokedRects;  // device width and height (pt) of every `re ... S`
  std::vector<Eigen::Vector2d> points;        // every m / l point, in device points
  std::vector<double> textSizes, textAngles;  // of each string: em in device points, degrees
};

PageContent interpret(const std::string& s) {
  PageContent page;
  std::vector<Matrix> stack;
  Matrix ctm, tm;
  double font = 0;
  std::vector<double> operands;
  std::string lastString;
  bool pendingRect = false;
  Eigen::Vector2d rect;
  for (std::size_t i = 0; i < s.size();) {
    const char ch = s[i];
    if (std::isspace(static_cast<unsigned char>(ch))) {
      ++i;
    } else if (ch == '%') {  // a comment runs to the end of its line
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (ch == '(') {
      lastString.clear();
      for (++i; i < s.size() && s[i] != ')'; ++i) {
        if (s[i] != '\\') {
          lastString += s[i];
        } else if (std::isdigit(static_cast<unsigned char>(s[i + 1]))) {
          lastString += static_cast<char>(std::stoi(s.substr(i + 1, 3), nullptr, 8));
          i += 3;
        } else {
          lastString += s[++i];
        }
      }
      ++i;
    } else if (ch == '[' || ch == ']') {
      ++i;
    } else {
      std::size_t j = i;
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])) && s[j] != '(' && s[j] != '[' &&
             s[j] != ']')
        ++j;
      const std::string token = s.substr(i, j - i);
      i = j;
      if (std::isdigit(static_cast<unsigned char>(token[0])) || token[0] == '-' || token[0] == '.') {
        operands.push_back(std::stod(token));
        continue;
      }
      if (token[0] == '/') continue;  // a name: the font's
      const auto& o = operands;
      if (token == "q") stack.push_back(ctm);
      if (token == "Q") ctm = stack.back(), stack.pop_back();
      if (token == "cm") ctm = concat({o[0], o[1], o[2], o[3], o[4], o[5]}, ctm);
      if (token == "Tm") tm = {o[0], o[1], o[2], o[3], o[4], o[5]};
      if (token == "m" || token == "l") page.points.push_back(ctm.apply(o[0], o[1]));
      if (token == "Tf") font = o[0];
      if (token == "Tj") {
        const Matrix t = concat(tm, ctm);
        page.strings.push_back(lastString);
        page.textSizes.push_back(font * std::hypot(t.a, t.b));
        page.textAngles.push_back(std::atan2(t.b, t.a) * 180 / M_PI);
      }
      if (token == "S" && pendingRect) page.strokedRects.push_back(rect);
      pendingRect = token == "re";
      if (pendingRect)
        rect = {std::hypot(ctm.a * o[2], ctm.b * o[2]), std::hypot(ctm.c * o[3], ctm.d * o[3])};
      operands.clear();
    }
  }
  return page;
}

struct Pdf {
  std::vector<std::string> mediaBoxes;  // per page, in page order
  std::vector<std::string> contents;    // per page
  int pageObjects = 0;                  // objects of /Type /Page
};

std::string object(const std::string& pdf, const std::map<int, std::size_t>& offsets, int n) {
  const std::size_t at = offsets.at(n);
  return pdf.substr(at, pdf.find("endobj", at) - at);
}

Pdf readPdf(const std::string& pdf) {
  Pdf out;
  EXPECT_EQ(pdf.rfind("%PDF-1.4\n", 0), 0u);
  EXPECT_EQ(pdf.substr(pdf.size() - 6), "%%EOF\n");
  const std::size_t startxref = pdf.rfind("startxref\n");
  const std::size_t xref = std::stoul(pdf.substr(startxref + 10));
  EXPECT_EQ(pdf.compare(xref, 5, "xref\n"), 0);
  std::istringstream table(pdf.substr(xref + 5));
  int first = 0, count = 0;
  table >> first >> count;
  std::map<int, std::size_t> offsets;
  for (int k = 0; k < count; ++k) {
    std::string offset, generation, kind;
    table >> offset >> generation >> kind;
    EXPECT_EQ(offset.size(), 10u);
    if (kind == "n") offsets[k] = std::stoul(offset);
  }
  const std::size_t trailer = pdf.find("trailer", xref);
  EXPECT_NE(pdf.find("/Size " + std::to_string(count), trailer), std::string::npos);
  // Every offset points at its own "N 0 obj".
  for (const auto& [n, at] : offsets)
    EXPECT_EQ(pdf.compare(at, std::to_string(n).size() + 6, std::to_string(n) + " 0 obj"), 0) << n;
  const std::regex page(R"(/Type\s*/Page[^s])");
  for (const auto& [n, at] : offsets) out.pageObjects += std::regex_search(object(pdf, offsets, n), page);

  // Pages in the order of the page tree's /Kids.
  std::smatch match;
  const std::string root = object(pdf, offsets, 1);
  EXPECT_TRUE(std::regex_search(root, match, std::regex(R"(/Pages (\d+) 0 R)")));
  const std::string pages = object(pdf, offsets, std::stoi(match[1]));
  EXPECT_TRUE(std::regex_search(pages, match, std::regex(R"(/Kids \[([^\]]*)\] /Count (\d+))")));
  const int declared = std::stoi(match[2]);
  std::istringstream kids(match[1].str());
  for (std::string n, g, r; kids >> n >> g >> r;) {
    const std::string p = object(pdf, offsets, std::stoi(n));
    EXPECT_TRUE(std::regex_search(p, match, std::regex(R"(/MediaBox \[([^\]]*)\])")));
    out.mediaBoxes.push_back(match[1]);
    EXPECT_NE(p.find("/F1 "), std::string::npos);
    EXPECT_TRUE(std::regex_search(p, match, std::regex(R"(/Contents (\d+) 0 R)")));
    const std::string stream = object(pdf, offsets, std::stoi(match[1]));
    EXPECT_TRUE(std::regex_search(stream, match, std::regex(R"(/Length (\d+))")));
    const std::size_t begin = stream.find("stream\n") + 7;
    const std::size_t length = std::stoul(match[1]);
    EXPECT_EQ(stream.compare(begin + length, 10, "\nendstream"), 0);
    // Pages are compressed (zlib); what they draw is read inflated.
    EXPECT_NE(stream.find("/Filter /FlateDecode"), std::string::npos);
    const std::string page = plush::testing::inflated(stream.substr(begin, length));
    EXPECT_FALSE(page.empty());
    out.contents.push_back(page);
  }
  EXPECT_EQ(declared, static_cast<int>(out.contents.size()));
  return out;
}

bool contains(const std::vector<std::string>& strings, const std::string& part) {
  for (const auto& s : strings)
    if (s.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(PatternPdf, PagesAreOverviewTilesAndSewingSheet) {
  const PatternDrawing d = sampleDrawing();
  PdfLayout layout;
  const std::string bytes = drawingToPdf(d, sampleSheet(100), {}, &layout);
  // A4 prints 190 x 277 mm: 500 x 300 mm needs 3 columns and 2 rows; 100 lines of 12 pt need 2 pages.
  EXPECT_EQ(layout.columns, 3);
  EXPECT_EQ(layout.rows, 2);
  const Pdf pdf = readPdf(bytes);
  EXPECT_EQ(pdf.pageObjects, layout.pages);
  EXPECT_EQ(layout.pages, 1 + layout.columns * layout.rows + 2);
  ASSERT_EQ(static_cast<int>(pdf.contents.size()), layout.pages);
  for (const auto& box : pdf.mediaBoxes) EXPECT_EQ(box, "0 0 595.276 841.890");
  EXPECT_EQ(bytes, drawingToPdf(d, sampleSheet(100), {}));  // deterministic

  // The sewing sheet: every line once, in order, on the last two pages.
  const PageContent s1 = interpret(pdf.contents[7]), s2 = interpret(pdf.contents[8]);
  std::vector<std::string> lines;
  for (const auto* page : {&s1, &s2})
    for (const auto& s : page->strings)
      if (s.rfind("Step ", 0) == 0) lines.push_back(s);
  EXPECT_EQ(lines, sampleSheet(100));
  EXPECT_TRUE(contains(s2.strings, "Step 100:"));
  EXPECT_FALSE(contains(s2.strings, "Step 1:"));

  // Without a sewing sheet there is no sheet page.
  PdfLayout bare;
  const Pdf none = readPdf(drawingToPdf(d, {}, {}, &bare));
  EXPECT_EQ(bare.pages, 7);
  EXPECT_EQ(none.pageObjects, 7);
}

TEST(PatternPdf, OverviewHasA50mmSquareAtTrueSize) {
  const Pdf pdf = readPdf(drawingToPdf(sampleDrawing(), {}, {}));
  const PageContent overview = interpret(pdf.contents[0]);
  int squares = 0;
  for (const auto& r : overview.strokedRects)
    squares += std::abs(r.x() - 50 * kPt) < 0.005 && std::abs(r.y() - 50 * kPt) < 0.005;
  EXPECT_EQ(squares, 1);
  EXPECT_TRUE(contains(overview.strings, "50 mm"));
  EXPECT_TRUE(contains(overview.strings, "test.off: 2 pieces, size 300 mm"));
  EXPECT_TRUE(contains(overview.strings, "The square below must measure 50 mm."));
  EXPECT_TRUE(contains(overview.strings, "3 x 2 pages"));
  EXPECT_TRUE(contains(overview.strings, "not to scale"));
  for (const char* cell : {"2", "3", "4", "5", "6", "7", "A1", "A3", "B1", "B3"})
    EXPECT_TRUE(std::find(overview.strings.begin(), overview.strings.end(), cell) != overview.strings.end())
        << cell;
}

TEST(PatternPdf, TilesAreOneToOneWithRowATheTop) {
  const PatternDrawing d = sampleDrawing();
  PdfLayout layout;
  const Pdf pdf = readPdf(drawingToPdf(d, {}, {}, &layout));
  std::vector<PageContent> tiles;
  for (int k = 1; k <= layout.columns * layout.rows; ++k) tiles.push_back(interpret(pdf.contents[k]));
  // Canvas (x, y) belongs to tile (row, column) and sits 1:1 at 10 mm + its offset in that tile.
  const double m = 10, w = 190, h = 277;
  auto expectOnItsTile = [&](const Eigen::Vector2d& p) {
    const int c = static_cast<int>(p.x() / w), r = static_cast<int>((d.heightMm - p.y()) / h);
    const Eigen::Vector2d device =
        kPt * Eigen::Vector2d(m + p.x() - c * w, m + p.y() - (d.heightMm - (r + 1) * h));
    bool found = false;
    for (const auto& q : tiles[r * layout.columns + c].points) found |= (q - device).norm() < 0.01;
    EXPECT_TRUE(found) << "canvas point " << p.transpose() << " on tile " << r << "," << c;
  };
  for (const auto& piece : d.pieces)
    for (const auto& path : piece.paths)
      for (const auto& p : path.points) expectOnItsTile(p);

  // Each text of the drawing is written on some tile, upright texts at their size.
  for (const auto& piece : d.pieces)
    for (const auto& t : piece.texts) {
      bool found = false;
      for (const auto& tile : tiles)
        for (std::size_t k = 0; k < tile.strings.size(); ++k)
          if (tile.strings[k] == t.text) {
            found = true;
            EXPECT_NEAR(tile.textSizes[k], kPt * t.heightMm / 0.72, 0.01) << t.text;
            EXPECT_NEAR(tile.textAngles[k], t.angleDeg, 0.05) << t.text;
          }
      EXPECT_TRUE(found) << t.text;
    }

  // The frame is the printable area; the headers name the neighbours.
  int frames = 0;
  for (const auto& r : tiles[0].strokedRects)
    frames += std::abs(r.x() - w * kPt) < 0.01 && std::abs(r.y() - h * kPt) < 0.01;
  EXPECT_EQ(frames, 1);
  EXPECT_TRUE(contains(tiles[0].strings, "Page 2 of 7, row A column 1"));
  EXPECT_TRUE(contains(tiles[0].strings, "right: A2"));
  EXPECT_TRUE(contains(tiles[0].strings, "below: B1"));
  EXPECT_FALSE(contains(tiles[0].strings, "left:"));
  EXPECT_FALSE(contains(tiles[0].strings, "above:"));
  EXPECT_TRUE(contains(tiles[4].strings, "left: B1, right: B3, above: A2"));
  EXPECT_TRUE(contains(tiles[4].strings, "1:1, 1 mm = 1 mm"));
}

TEST(PatternPdf, LetterPaper) {
  PdfOptions letter;
  letter.paper = Paper::Letter;
  PdfLayout layout;
  const Pdf pdf = readPdf(drawingToPdf(sampleDrawing(), sampleSheet(3), letter, &layout));
  ASSERT_FALSE(pdf.mediaBoxes.empty());
  for (const auto& box : pdf.mediaBoxes) EXPECT_EQ(box, "0 0 612.000 792.000");
  EXPECT_EQ(pdf.pageObjects, layout.pages);
  EXPECT_EQ(layout.pages, 1 + layout.columns * layout.rows + 1);
  Paper paper = Paper::A4;
  EXPECT_FALSE(valueOf(kPapers, "A5", paper));
}

// A3 for a home printer that takes it, A0 for a copy shop: the same
// drawing on fewer, larger pages, at the same 1:1.
TEST(PatternPdf, A3AndA0PagesHoldMoreOfThePatternEach) {
  PdfLayout a4Layout;
  drawingToPdf(sampleDrawing(), sampleSheet(3), {}, &a4Layout);
  Paper paper = Paper::A4;
  for (const auto& [name, box] : {std::pair<const char*, const char*>{"A3", "0 0 841.890 1190.551"},
                                  std::pair<const char*, const char*>{"A0", "0 0 2383.937 3370.394"}}) {
    ASSERT_TRUE(valueOf(kPapers, name, paper)) << name;
    PdfOptions options;
    options.paper = paper;
    PdfLayout layout;
    const Pdf pdf = readPdf(drawingToPdf(sampleDrawing(), sampleSheet(3), options, &layout));
    ASSERT_FALSE(pdf.mediaBoxes.empty());
    for (const auto& b : pdf.mediaBoxes) EXPECT_EQ(b, box) << name;
    EXPECT_LE(layout.columns * layout.rows, a4Layout.columns * a4Layout.rows) << name;
    if (paper == Paper::A0) {
      EXPECT_EQ(layout.columns * layout.rows, 1);
    }
  }
}

// ---- DXF ----

namespace {

struct Entity {
  std::string type;
  std::multimap<int, std::string> codes;
  std::vector<Eigen::Vector2d> vertices;  // of a POLYLINE
  std::string value(int code) const {
    auto it = codes.find(code);
    return it == codes.end() ? "" : it->second;
  }
};

std::vector<std::pair<int, std::string>> readPairs(const std::string& dxf) {
  std::vector<std::pair<int, std::string>> pairs;
  std::istringstream in(dxf);
  for (std::string code, value; std::getline(in, code) && std::getline(in, value);)
    pairs.push_back({std::stoi(code), value});
  return pairs;
}

// The entities between `from` and the pair 0/`until`, with VERTEXes folded into their POLYLINE.
std::vector<Entity> entities(const std::vector<std::pair<int, std::string>>& pairs, std::size_t& k,
                             const std::string& until) {
  std::vector<Entity> out;
  while (k < pairs.size() && !(pairs[k].first == 0 && pairs[k].second == until)) {
    Entity e{pairs[k].second, {}, {}};
    for (++k; k < pairs.size() && pairs[k].first != 0; ++k) e.codes.insert(pairs[k]);
    if (e.type == "VERTEX" && !out.empty() && out.back().type == "POLYLINE")
      out.back().vertices.push_back({std::stod(e.value(10)), std::stod(e.value(20))});
    else if (e.type != "SEQEND")
      out.push_back(e);
  }
  return out;
}

}  // namespace

TEST(PatternDxf, AstmLayersBlocksBoundariesAndNotches) {
  const PatternDrawing d = sampleDrawing();
  const std::string dxf = drawingToDxf(d);
  EXPECT_EQ(dxf, drawingToDxf(d));
  const auto pairs = readPairs(dxf);
  ASSERT_FALSE(pairs.empty());
  EXPECT_EQ(pairs.back(), (std::pair<int, std::string>{0, "EOF"}));
  auto find = [&](int code, const std::string& value, std::size_t from = 0) {
    for (std::size_t k = from; k < pairs.size(); ++k)
      if (pairs[k].first == code && pairs[k].second == value) return k;
    return pairs.size();
  };
  const std::size_t version = find(9, "$ACADVER");
  ASSERT_LT(version + 1, pairs.size());
  EXPECT_EQ(pairs[version + 1].second, "AC1009");
  EXPECT_EQ(pairs[find(9, "$INSUNITS") + 1], (std::pair<int, std::string>{70, "4"}));

  std::size_t k = find(2, "LAYER");
  ASSERT_LT(k, pairs.size());
  ++k;
  std::set<std::string> layers;
  for (const auto& e : entities(pairs, k, "ENDTAB"))
    if (e.type == "LAYER") layers.insert(e.value(2));
  for (const char* layer : {"1", "4", "7", "8", "14", "15"}) EXPECT_TRUE(layers.count(layer)) << layer;

  // The blocks, one per piece, and what each holds.
  k = find(2, "BLOCKS");
  ASSERT_LT(k, pairs.size());
  std::map<std::string, std::vector<Entity>> blocks;
  for (k = find(0, "BLOCK", k); k < pairs.size() && pairs[k].second == "BLOCK"; ++k) {
    std::string name;
    for (++k; pairs[k].first != 0; ++k)
      if (pairs[k].first == 2) name = pairs[k].second;
    EXPECT_FALSE(blocks.count(name));
    blocks[name] = entities(pairs, k, "ENDBLK");
    for (++k; pairs[k].first != 0; ++k) {
    }  // ENDBLK's own pairs
    --k;
  }
  ASSERT_EQ(blocks.size(), 2u);
  int notchLines = 0, expectedNotchLines = 0;
  for (const auto& piece : d.pieces) {
    ASSERT_TRUE(blocks.count(piece.id)) << piece.id;
    int boundaries = 0, sewLines = 0;
    for (const auto& e : blocks[piece.id]) {
      if (e.type == "POLYLINE" && e.value(8) == "1") {
        ++boundaries;
        EXPECT_EQ(std::stoi(e.value(70)) & 1, 1) << piece.id;  // closed
        // The cut line, or the sew line of a piece without one.
        const DrawPath& outline = piece.paths[0];
        ASSERT_EQ(e.vertices.size(), outline.points.size()) << piece.id;
        for (std::size_t v = 0; v < outline.points.size(); ++v)
          EXPECT_LT((e.vertices[v] - outline.points[v]).norm(), 1e-3) << piece.id;
      }
      sewLines += e.type == "POLYLINE" && e.value(8) == "14";
      notchLines += e.type == "LINE" && e.value(8) == "4";
    }
    EXPECT_EQ(boundaries, 1) << piece.id;
    EXPECT_EQ(sewLines, 1) << piece.id;
    for (const auto& p : piece.paths)
      if (p.layer == DrawLayer::Notch) expectedNotchLines += static_cast<int>(p.points.size()) - 1;
  }
  EXPECT_EQ(expectedNotchLines, 5);
  EXPECT_EQ(notchLines, expectedNotchLines);

  auto texts = [&](const std::string& block) {
    std::vector<Entity> out;
    for (const auto& e : blocks[block])
      if (e.type == "TEXT" && e.value(8) == "15") out.push_back(e);
    return out;
  };
  auto hasText = [&](const std::string& block, const std::string& t) {
    for (const auto& e : texts(block))
      if (e.value(1) == t) return true;
    return false;
  };
  EXPECT_TRUE(hasText("P1", "Piece Name: P1"));
  EXPECT_TRUE(hasText("P1", "Quantity: 2"));
  EXPECT_TRUE(hasText("P2", "Piece Name: P2"));
  EXPECT_TRUE(hasText("P2", "Quantity: 1"));
  EXPECT_TRUE(hasText("P1", "fold (a) \\ b"));
  int grain = 0;
  for (const auto& e : blocks["P1"]) grain += e.type == "LINE" && e.value(8) == "7";
  EXPECT_EQ(grain, 3);
  for (const auto& e : texts("P1"))
    if (e.value(1) == "S2") {  // centred on its point, rotated
      EXPECT_EQ(e.value(72), "1");
      EXPECT_EQ(e.value(73), "2");
      EXPECT_EQ(e.value(11), "196.000");
      EXPECT_EQ(e.value(21), "150.000");
      EXPECT_EQ(e.value(50), "90.000");
      EXPECT_EQ(e.value(40), "2.500");
    }

  // One INSERT per piece, at the origin.
  k = find(2, "ENTITIES");
  ASSERT_LT(k, pairs.size());
  ++k;
  std::vector<std::string> inserted;
  for (const auto& e : entities(pairs, k, "ENDSEC"))
    if (e.type == "INSERT") {
      inserted.push_back(e.value(2));
      EXPECT_EQ(e.value(10), "0.000");
      EXPECT_EQ(e.value(20), "0.000");
    }
  EXPECT_EQ(inserted, (std::vector<std::string>{"P1", "P2"}));
}
