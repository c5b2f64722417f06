// DXF import through dxflib (see dxf_import.h). The text is checked first (binary sentinel,
// group-code structure, end at EOF) so that dxflib only ever sees a well-formed pair stream.
#include "formats/dxf_import.h"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "common/files.h"
#include "formats/dxf_chains.h"

namespace asip {
namespace {

constexpr double kMaxRadiusM = 1000.0;  // arcs beyond the scene extent limit are refused
constexpr double kMaxCoordM = 1e6;      // |coordinate| beyond this is not a floor plan
// A bulge arc longer than the walls a scene may hold is refused before it is sampled.
const double kMaxArcM = SceneLimits{}.max_wall_length_m;
// Sampling stops past the points a scene may hold (each piece is counted as it is drawn).
const size_t kMaxPoints = static_cast<size_t>(SceneLimits{}.max_points);

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// Group codes whose values are real numbers (coordinates, radii, angles, bulges, ...).
bool IsRealCode(long g) {
  return (g >= 10 && g <= 59) || (g >= 110 && g <= 149) || (g >= 210 && g <= 239) ||
         (g >= 1010 && g <= 1059);
}

// A value that is a finite number and nothing else (dxflib would read junk as 0).
bool IsFiniteNumber(const std::string& v) {
  const std::string t = Trim(v);
  char* end = nullptr;
  const double x = std::strtod(t.c_str(), &end);
  return !t.empty() && *end == '\0' && std::isfinite(x);
}

// Checks the pair structure up to "0 / EOF" and that the real-valued group codes of the
// ENTITIES section hold finite numbers; throws on a problem.
void CheckStructure(const std::string& text, const std::string& file) {
  if (text.rfind("AutoCAD Binary DXF", 0) == 0) {
    throw InputError(fmt::format("{}: binary DXF is not supported (save it as ASCII DXF)", file));
  }
  std::istringstream in(text);
  std::string code, value;
  int line = 0;
  bool any_section = false, eof = false, in_entities = false, section_name_next = false;
  while (std::getline(in, code)) {
    ++line;
    const std::string c = Trim(code);
    if (c.empty() && in.peek() == EOF) break;
    char* end = nullptr;
    const long g = std::strtol(c.c_str(), &end, 10);
    if (c.empty() || *end != '\0') {
      throw InputError(
          fmt::format("{}: line {}: group code '{}' is not an integer (not an "
                      "ASCII DXF file?)",
                      file, line, c.substr(0, 20)));
    }
    if (!std::getline(in, value)) {
      throw InputError(fmt::format("{}: line {}: group code {} has no value line", file, line, g));
    }
    ++line;
    const std::string v = Trim(value);
    if (section_name_next && g == 2) in_entities = v == "ENTITIES";
    section_name_next = g == 0 && v == "SECTION";
    if (g == 0 && v == "SECTION") any_section = true;
    if (g == 0 && v == "ENDSEC") in_entities = false;
    if (g == 0 && v == "EOF") {
      eof = true;
      break;
    }
    if (in_entities && IsRealCode(g) && !IsFiniteNumber(value)) {
      throw InputError(fmt::format("{}: line {}: group code {} value '{}' is not a finite number",
                                   file, line, g, v.substr(0, 20)));
    }
  }
  if (!any_section) throw InputError(fmt::format("{}: no SECTION: not a DXF file", file));
  if (!eof) {
    throw InputError(
        fmt::format("{}: line {}: the file ends without 0 / EOF (truncated?)", file, line));
  }
}

// Collects drawable model-space entities as pieces in metres.
class Reader : public DL_CreationAdapter {
 public:
  Reader(const DxfImportOptions& o, double unit_m) : o_(o), unit_(unit_m) {
    for (const std::string& l : o.layers) layers_.push_back(Lower(l));
  }
  void processCodeValuePair(unsigned int code, const std::string&) override {
    ++pairs_;
    if (code == 0) {
      entity_line_ = zero_line_;
      zero_line_ = 2 * pairs_ - 1;
    }
  }
  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") insunits_ = value;
  }
  void addBlock(const DL_BlockData&) override { in_block_ = true; }
  void endBlock() override { in_block_ = false; }
  void addLine(const DL_LineData& d) override {
    if (!Wanted()) return;
    mirror_ = false;  // LINE end points are in world coordinates
    Add({Vec2(d.x1, d.y1) * unit_, Vec2(d.x2, d.y2) * unit_}, false, "LINE");
  }
  void addArc(const DL_ArcData& d) override {
    if (too_many_points || !Wanted()) return;
    if (!Radius(d.radius, "ARC")) return;
    double a0 = d.angle1, a1 = d.angle2;
    while (a1 <= a0) a1 += 360.0;
    Polyline2 pts = SampleArc(Vec2(d.cx, d.cy) * unit_, d.radius * unit_, DegToRad(a0),
                              DegToRad(a1), o_.arc_chord_m);
    Add(Mirror(std::move(pts)), false, "ARC");
  }
  void addCircle(const DL_CircleData& d) override {
    if (too_many_points || !Wanted()) return;
    if (!Radius(d.radius, "CIRCLE")) return;
    Polyline2 pts =
        SampleArc(Vec2(d.cx, d.cy) * unit_, d.radius * unit_, 0, 2 * kPi, o_.arc_chord_m);
    pts.pop_back();
    Add(Mirror(std::move(pts)), true, "CIRCLE");
  }
  void addPolyline(const DL_PolylineData& d) override {
    Flush();
    if (!Wanted()) return;
    if (d.flags & (16 | 64)) {  // polygon and polyface meshes are not outlines
      ++ignored_;
      return;
    }
    poly_ = Poly{{}, {}, (d.flags & 1) != 0, entity_line_, getExtrusion()->getDirection()[2] < 0};
    in_poly_ = true;
  }
  void addVertex(const DL_VertexData& d) override {
    if (!in_poly_) return;
    poly_.v.emplace_back(d.x, d.y);
    poly_.bulge.push_back(d.bulge);
  }
  void endEntity() override { Flush(); }
  void addInsert(const DL_InsertData&) override { ++ignored_; }
  void addText(const DL_TextData&) override { ++ignored_; }
  void addMText(const DL_MTextData&) override { ++ignored_; }
  void addSpline(const DL_SplineData&) override { ++ignored_; }
  void addEllipse(const DL_EllipseData&) override { ++ignored_; }
  void addPoint(const DL_PointData&) override { ++ignored_; }
  void addHatch(const DL_HatchData&) override { ++ignored_; }
  void addSolid(const DL_SolidData&) override { ++ignored_; }

  void Flush() {
    if (!in_poly_) return;
    in_poly_ = false;
    const int line = entity_line_;
    entity_line_ = poly_.line;
    Polyline2 pts;
    const size_t n = poly_.v.size();
    for (size_t i = 0; i < n && !too_many_points; ++i) {
      if (!Finite(poly_.v[i].x(), poly_.v[i].y())) {
        Skip("POLYLINE vertex is not a finite number");
        entity_line_ = line;
        return;
      }
      const Vec2 p = poly_.v[i] * unit_;
      if (i == 0) pts.push_back(p);
      if (i + 1 < n || poly_.closed) {
        const Vec2 q = poly_.v[(i + 1) % n] * unit_;
        const double b =
            std::clamp(std::isfinite(poly_.bulge[i]) ? poly_.bulge[i] : 0.0, -1e3, 1e3);
        // Arc length of the bulge: chord x (theta / 2) / sin(theta / 2), theta = 4 atan(b).
        const double half = 2.0 * std::atan(std::abs(b));
        const double arc = half > 1e-9 ? (q - p).norm() * half / std::sin(half) : 0.0;
        if (!(arc <= kMaxArcM) || (p.cwiseAbs().array() > kMaxCoordM).any() ||
            (q.cwiseAbs().array() > kMaxCoordM).any()) {
          Skip(fmt::format("POLYLINE has a vertex beyond {:g} m or an arc longer than {:g} m",
                           kMaxCoordM, kMaxArcM));
          entity_line_ = line;
          return;
        }
        for (const Vec2& r : BulgeArc(p, q, b, o_.arc_chord_m)) {
          pts.push_back(r);
        }
        too_many_points = pts.size() + points_ > kMaxPoints;
      }
    }
    if (poly_.closed && pts.size() > 1) pts.pop_back();  // the closing point repeats the first
    mirror_ = poly_.mirror;
    Add(Mirror(std::move(pts)), poly_.closed, "POLYLINE");
    mirror_ = false;
    entity_line_ = line;
  }

  std::vector<DrawnPiece> pieces;
  bool too_many_points = false;  // more than kMaxPoints drawn: nothing more is sampled
  int entities = 0, skipped = 0, ignored_ = 0, insunits_ = -1;
  std::string first_problem;

 private:
  struct Poly {
    Polyline2 v;
    std::vector<double> bulge;
    bool closed = false;
    int line = 0;
    bool mirror = false;
  };
  bool Wanted() {
    if (in_block_) {
      ++ignored_;
      return false;
    }
    if (!layers_.empty() &&
        std::find(layers_.begin(), layers_.end(), Lower(attributes.getLayer())) == layers_.end()) {
      ++ignored_;
      return false;
    }
    mirror_ = getExtrusion()->getDirection()[2] < 0;
    return true;
  }
  static bool Finite(double x, double y) {
    return std::isfinite(x) && std::isfinite(y) && std::abs(x) < 1e12 && std::abs(y) < 1e12;
  }
  Polyline2 Mirror(Polyline2 pts) const {
    if (mirror_) {
      for (Vec2& p : pts) p.x() = -p.x();
    }
    return pts;
  }
  bool Radius(double r, const char* what) {
    if (!(r > 0) || !std::isfinite(r)) {
      Skip(fmt::format("{} radius {} is not positive", what, r));
      return false;
    }
    if (r * unit_ > kMaxRadiusM) {
      Skip(fmt::format("{} radius {:g} m exceeds {:g} m", what, r * unit_, kMaxRadiusM));
      return false;
    }
    return true;
  }
  void Skip(const std::string& what) {
    ++skipped;
    if (first_problem.empty()) first_problem = fmt::format("line {}: {}", entity_line_, what);
  }
  void Add(Polyline2 pts, bool closed, const char* what) {
    points_ += pts.size();
    if (points_ > kMaxPoints) too_many_points = true;
    if (too_many_points) return;
    for (const Vec2& p : pts) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || std::abs(p.x()) > kMaxCoordM ||
          std::abs(p.y()) > kMaxCoordM) {
        Skip(fmt::format("{} has a coordinate that is not finite or beyond {:g} m", what,
                         kMaxCoordM));
        return;
      }
    }
    if (pts.size() < (closed ? 3u : 2u)) {
      Skip(fmt::format("{} has too few points", what));
      return;
    }
    ++entities;
    pieces.push_back({std::move(pts), closed, entity_line_});
  }

  const DxfImportOptions& o_;
  double unit_;
  std::vector<std::string> layers_;
  int pairs_ = 0, zero_line_ = 0, entity_line_ = 0;
  size_t points_ = 0;  // drawn so far
  bool in_block_ = false, in_poly_ = false, mirror_ = false;
  Poly poly_;
};

// Metres per unit of a $INSUNITS code, 0 when unsupported.
double InsUnitsToMetres(int code) {
  switch (code) {
    case 0:
    case 6:
      return 1.0;
    case 1:
      return 0.0254;
    case 2:
      return 0.3048;
    case 4:
      return 0.001;
    case 5:
      return 0.01;
    case 7:
      return 1000.0;
    case 10:
      return 0.9144;
    case 14:
      return 0.1;
    default:
      return 0.0;
  }
}

}  // namespace

double UnitToMetres(const std::string& unit) {
  const std::string u = Lower(unit);
  if (u == "m") return 1.0;
  if (u == "mm") return 0.001;
  if (u == "cm") return 0.01;
  if (u == "dm") return 0.1;
  if (u == "km") return 1000.0;
  if (u == "in") return 0.0254;
  if (u == "ft") return 0.3048;
  if (u == "yd") return 0.9144;
  throw InputError(fmt::format("units: '{}' is not one of m, mm, cm, in, ft", unit));
}

Scene ImportDxf(const std::string& path, const DxfImportOptions& options, DxfImportReport* report) {
  CheckStructure(ReadFileText(path), path);
  DxfImportReport rep;
  // $INSUNITS comes from the header, read in a first pass; the drawing in a second.
  double unit = 1.0;
  if (!options.units.empty()) {
    unit = UnitToMetres(options.units);
    rep.unit_source = "units " + options.units;
  } else {
    Reader header(options, 1.0);
    DL_Dxf().in(path, &header);
    unit = InsUnitsToMetres(std::max(0, header.insunits_));
    if (unit == 0.0) {
      throw InputError(
          fmt::format("{}: $INSUNITS {} is not supported; give the units (m, mm, cm, in or ft)",
                      path, header.insunits_));
    }
    rep.unit_source = header.insunits_ > 0 ? fmt::format("$INSUNITS {}", header.insunits_)
                                           : std::string("default (metres)");
  }
  rep.unit_m = unit;
  // dxflib reports group codes (hence line numbers) only when it reads the file itself; the
  // structure check above has vetted the file up to its EOF, where dxflib stops.
  Reader reader(options, unit);
  if (!DL_Dxf().in(path, &reader)) throw InputError(fmt::format("{}: dxflib cannot read it", path));
  reader.Flush();
  if (reader.too_many_points) {
    throw InputError(fmt::format("{}: the drawing has more than the {} points a scene may hold",
                                 path, kMaxPoints));
  }
  rep.entities = reader.entities;
  rep.skipped = reader.skipped;
  rep.ignored = reader.ignored_;
  rep.first_problem = reader.first_problem;
  if (reader.pieces.empty()) {
    if (!reader.first_problem.empty()) {
      throw InputError(fmt::format("{}: {} (nothing else drawable)", path, reader.first_problem));
    }
    std::string layers;
    for (const std::string& l : options.layers) layers += (layers.empty() ? "" : ",") + l;
    throw InputError(fmt::format(
        "{}: no drawable entities (LINE, LWPOLYLINE, POLYLINE, ARC, CIRCLE) in model space{}{}",
        path, layers.empty() ? "" : " on layers " + layers,
        reader.ignored_ ? fmt::format("; {} other entities ignored", reader.ignored_) : ""));
  }
  ChainSceneOptions co;
  co.wall_height = options.wall_height;
  co.wall_thickness = options.wall_thickness;
  co.snap_m = options.join_tolerance_m;
  ChainSceneReport cr;
  Scene scene;
  try {
    scene = SceneFromChains(JoinPieces(reader.pieces, options.join_tolerance_m), co, &cr);
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
  rep.footprints = cr.footprints;
  rep.open_walls = cr.open_walls;
  rep.outside = cr.outside;
  rep.self_crossing = cr.self_crossing;
  if (options.start) {
    scene.start = *options.start;
    scene.has_start = true;
  }
  try {
    ValidateScene(scene);
  } catch (const SceneError& e) {
    throw InputError(fmt::format("{}: imported scene: {}: {}", path, e.path(), e.what()));
  }
  if (report) *report = rep;
  return scene;
}

}  // namespace asip
