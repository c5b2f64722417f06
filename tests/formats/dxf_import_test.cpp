// DXF import: files written with dxflib's own writer, a hand-written R12 file, units and
// layers, joining within a tolerance, and one-line errors for the hostile real files.
#include "formats/dxf_import.h"

#include <dxflib/dl_dxf.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "formats/dxf_chains.h"
#include "formats/json_util.h"
#include "geometry/polygon.h"
#include "testing/errors.h"
#include "testing/files.h"

namespace asip {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::string& path, const DxfImportOptions& o = {}) {
  return test::OneLineErrorText<InputError>([&] { ImportDxf(path, o); });
}

class Dxf : public ::testing::Test {
 protected:
  std::string P(const std::string& name) const { return dir_.File(name); }

  // A 10 x 8 m room in millimetres ($INSUNITS 4): the boundary as four LINEs with a 2 mm gap
  // at one corner, a CIRCLE column, an open L wall as an LWPOLYLINE, a rounded block as an
  // LWPOLYLINE with bulges, and an ARC on layer FURNITURE.
  std::string WriteRoom(const std::string& name, DL_Codes::version version) {
    DL_Dxf dxf;
    std::unique_ptr<DL_WriterA> dw(dxf.out(P(name).c_str(), version));
    EXPECT_TRUE(dw != nullptr);
    dxf.writeHeader(*dw);
    dw->dxfString(9, "$INSUNITS");
    dw->dxfInt(70, 4);
    dw->sectionEnd();
    dw->sectionEntities();
    const DL_Attributes walls("WALLS", 256, -1, "BYLAYER", 1.0);
    const DL_Attributes furniture("FURNITURE", 256, -1, "BYLAYER", 1.0);
    dxf.writeLine(*dw, DL_LineData(0, 0, 0, 10000, 0, 0), walls);
    dxf.writeLine(*dw, DL_LineData(10000, 0, 0, 10000, 8000, 0), walls);
    dxf.writeLine(*dw, DL_LineData(10000, 8000, 0, 0, 8000, 0), walls);
    dxf.writeLine(*dw, DL_LineData(0, 8000, 0, 0, 2, 0), walls);  // 2 mm short of the corner
    dxf.writeCircle(*dw, DL_CircleData(7000, 2000, 0, 300), walls);
    dxf.writePolyline(*dw, DL_PolylineData(3, 0, 0, 0), walls);
    dxf.writeVertex(*dw, DL_VertexData(2000, 5000, 0, 0));
    dxf.writeVertex(*dw, DL_VertexData(5000, 5000, 0, 0));
    dxf.writeVertex(*dw, DL_VertexData(5000, 6500, 0, 0));
    dxf.writePolylineEnd(*dw);
    // A 1 x 1 m block whose right side is a half circle (bulge 1).
    dxf.writePolyline(*dw, DL_PolylineData(4, 0, 0, 1), walls);
    dxf.writeVertex(*dw, DL_VertexData(2000, 1500, 0, 0));
    dxf.writeVertex(*dw, DL_VertexData(3000, 1500, 0, 1.0));
    dxf.writeVertex(*dw, DL_VertexData(3000, 2500, 0, 0));
    dxf.writeVertex(*dw, DL_VertexData(2000, 2500, 0, 0));
    dxf.writePolylineEnd(*dw);
    dxf.writeArc(*dw, DL_ArcData(8000, 6000, 0, 500, 0, 180), furniture);
    dw->sectionEnd();
    dw->dxfEOF();
    dw->close();
    return P(name);
  }
  void Write(const std::string& name, const std::string& text) const { dir_.Write(name, text); }
  const test::TempDir dir_{"asip_dxf_" + test::TestName()};
};

double Area(const Polyline2& p) { return std::abs(SignedArea(p)); }

void ExpectRoom(const Scene& s) {
  const auto [lo, hi] = Bounds(s.boundary);
  EXPECT_NEAR(lo.x(), 0.0, 1e-9);
  EXPECT_NEAR(hi.x(), 10.0, 1e-9);
  EXPECT_NEAR(hi.y(), 8.0, 1e-9);
  EXPECT_NEAR(Area(s.boundary), 80.0, 0.01);
  int closed = 0, open = 0;
  for (const Wall& w : s.walls) (w.closed ? closed : open) += 1;
  EXPECT_EQ(closed, 2);  // column and rounded block
  EXPECT_EQ(open, 2);    // the L wall and the arc
  for (const Wall& w : s.walls) {
    if (!w.closed) continue;
    const auto [a, b] = Bounds(w.points);
    if (a.x() > 6) {  // the column: r = 0.3 m, chords inscribed
      EXPECT_NEAR(Area(w.points), kPi * 0.09, 0.01);
    } else {  // 1 x 1 m square plus a half disc of r = 0.5 m
      EXPECT_NEAR(Area(w.points), 1.0 + 0.5 * kPi * 0.25, 0.01);
      EXPECT_NEAR(b.x(), 3.5, 1e-3);
    }
  }
  EXPECT_NO_THROW(ValidateScene(s));
}

TEST_F(Dxf, DxflibWriterR2000InMillimetres) {
  DxfImportReport r;
  const Scene s = ImportDxf(WriteRoom("room2000.dxf", DL_Codes::AC1015), {}, &r);
  EXPECT_DOUBLE_EQ(r.unit_m, 0.001);
  EXPECT_EQ(r.unit_source, "$INSUNITS 4");
  EXPECT_EQ(r.entities, 8);
  ExpectRoom(s);
}

TEST_F(Dxf, DxflibWriterR12) { ExpectRoom(ImportDxf(WriteRoom("room12.dxf", DL_Codes::AC1009))); }

TEST_F(Dxf, LayersUnitsAndJoinTolerance) {
  const std::string path = WriteRoom("room.dxf", DL_Codes::AC1015);
  DxfImportOptions o;
  o.layers = {"walls"};  // case-insensitive
  Scene s = ImportDxf(path, o);
  EXPECT_EQ(s.walls.size(), 3u);  // no arc
  o.layers = {"NOPE"};
  EXPECT_NE(ErrorOf(path, o).find("no drawable entities (LINE, LWPOLYLINE, POLYLINE, ARC, CIRCLE) "
                                  "in model space on layers NOPE"),
            std::string::npos);
  // A 1 mm join tolerance leaves the 2 mm corner gap open: the rounded block is then the
  // outermost closed outline, and everything else lies outside it.
  o.layers.clear();
  o.join_tolerance_m = 0.001;
  DxfImportReport r;
  s = ImportDxf(path, o, &r);
  EXPECT_NEAR(Area(s.boundary), 1.0 + 0.5 * kPi * 0.25, 0.01);
  EXPECT_EQ(r.outside, 4);  // the open chain of four lines, the column, the L wall, the arc
  EXPECT_TRUE(s.walls.empty());
  // --units overrides $INSUNITS: centimetres make it a 100 x 80 m hall.
  DxfImportOptions cm;
  cm.units = "cm";
  cm.join_tolerance_m = 0.05;  // the gap is 2 cm now
  s = ImportDxf(path, cm);
  EXPECT_NEAR(Area(s.boundary), 8000.0, 1.0);
  cm.units = "furlong";
  EXPECT_NE(ErrorOf(path, cm).find("units: 'furlong' is not one of m, mm, cm, in, ft"),
            std::string::npos);
}

TEST_F(Dxf, HandWrittenR12) {
  const std::string path = std::string(ASIP_TEST_DATA_DIR) + "/room_r12.dxf";
  DxfImportReport r;
  const Scene s = ImportDxf(path, {}, &r);
  EXPECT_EQ(r.unit_source, "default (metres)");
  EXPECT_NEAR(Area(s.boundary), 96.0, 1e-9);
  ASSERT_EQ(s.walls.size(), 3u);
  // The two LINEs meeting at (6, 5) are one open wall of three points.
  int three = 0;
  for (const Wall& w : s.walls) three += !w.closed && w.points.size() == 3 ? 1 : 0;
  EXPECT_EQ(three, 1);
  DxfImportOptions o;
  o.start = Vec3(1, 1, 1);
  o.wall_height = 2.0;
  const Scene t = ImportDxf(path, o);
  EXPECT_TRUE(t.has_start);
  EXPECT_DOUBLE_EQ(t.wall_height, 2.0);
  o.start = Vec3(9, 3, 1);  // inside the column
  EXPECT_NE(ErrorOf(path, o).find("imported scene: start: not in free space"), std::string::npos);
}

TEST_F(Dxf, StructuralErrorsNameTheLine) {
  Write("bin.dxf", std::string("AutoCAD Binary DXF\r\n\x1a\0", 22) + "junk");
  EXPECT_NE(ErrorOf(P("bin.dxf")).find("bin.dxf: binary DXF is not supported"), std::string::npos);
  Write("code.dxf", "  0\nSECTION\n  2\nENTITIES\nxx\nLINE\n");
  EXPECT_NE(ErrorOf(P("code.dxf")).find("code.dxf: line 5: group code 'xx' is not an integer"),
            std::string::npos);
  Write("odd.dxf", "  0\nSECTION\n  2\n");
  EXPECT_NE(ErrorOf(P("odd.dxf")).find("line 3: group code 2 has no value line"),
            std::string::npos);
  Write("text.dxf", "hello\nworld\n");
  EXPECT_NE(ErrorOf(P("text.dxf")).find("not an integer"), std::string::npos);
  Write("empty.dxf", "");
  EXPECT_NE(ErrorOf(P("empty.dxf")).find("empty.dxf: empty file"), std::string::npos);
  Write("r0.dxf",
        "  0\nSECTION\n  2\nENTITIES\n  0\nCIRCLE\n  8\n0\n 10\n1\n 20\n1\n 40\n0\n"
        "  0\nENDSEC\n  0\nEOF\n");
  EXPECT_NE(ErrorOf(P("r0.dxf")).find("r0.dxf: line 5: CIRCLE radius 0 is not positive"),
            std::string::npos);
}

TEST(DxfChains, BulgeAndJoin) {
  // Bulge 1 is a half circle: its midpoint lies r = 0.5 off the chord, to the right when
  // going from (0,0) to (1,0) counter-clockwise.
  const Polyline2 arc = BulgeArc({0, 0}, {1, 0}, 1.0, 0.05);
  ASSERT_GE(arc.size(), 8u);
  EXPECT_NEAR(arc.back().x(), 1.0, 1e-12);
  double min_y = 0;
  for (const Vec2& p : arc) min_y = std::min(min_y, p.y());
  EXPECT_NEAR(min_y, -0.5, 1e-3);
  // Three pieces in a triangle, given in scrambled directions, join into one loop.
  const std::vector<DrawnPiece> pieces = {
      {{{0, 0}, {4, 0}}, false, 1}, {{{0, 3}, {4, 0.004}}, false, 2}, {{{0, 3}, {0, 0}}, false, 3}};
  const auto joined = JoinPieces(pieces, 0.01);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_TRUE(joined[0].closed);
  EXPECT_EQ(joined[0].points.size(), 3u);
  EXPECT_NEAR(std::abs(SignedArea(joined[0].points)), 6.0, 1e-9);
}

// The real files of ../shared/data/dxf: what is drawable is read, the rest is a clear error.
struct RealDxf {
  const char* file;
  const char* error;  // empty: imports
};

class RealDxfFiles : public ::testing::TestWithParam<RealDxf> {};

TEST_P(RealDxfFiles, ImportOrOneLineError) {
  const std::string path = std::string(ASIP_SHARED_DATA_DIR) + "/dxf/" + GetParam().file;
  if (!fs::exists(path)) GTEST_SKIP() << "no shared data at " << path;
  const std::string err = ErrorOf(path);
  if (std::string(GetParam().error).empty()) {
    EXPECT_EQ(err, "(no error)");
  } else {
    EXPECT_NE(err.find(GetParam().error), std::string::npos) << err;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Ezdxf, RealDxfFiles,
    ::testing::Values(
        RealDxf{"bin_dxf_r13.dxf", "bin_dxf_r13.dxf: binary DXF is not supported"},
        RealDxf{"Minimal_DXF_AC1009.dxf", "no drawable entities"},
        RealDxf{"circle_radius_le_0.dxf", "line 2001: CIRCLE radius 0 is not positive"},
        RealDxf{"R12_with_trash_beyond_EOF.dxf", ""}, RealDxf{"cc_dxflib.dxf", ""},
        RealDxf{"AC1003_LINE_Example.dxf", ""}, RealDxf{"1_polylines.dxf", ""},
        RealDxf{"POLI-ALL210_12.DXF", ""},
        RealDxf{"ASCII_R12.dxf", "no closed outline to use as the boundary (1 open chains)"},
        RealDxf{"6_closed_loop_with_arcs.dxf", "1 closed outline that crosses itself"}),
    [](const auto& info) {
      std::string n = info.param.file;
      for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return n;
    });

}  // namespace
}  // namespace asip
