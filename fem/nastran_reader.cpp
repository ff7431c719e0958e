// read_nastran_deck: NASTRAN bulk data -> fem::Model (the cards and their
// mapping are listed in fem/fe_deck.hpp; the tokenizer is fem/bulk_data_cards).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <set>

#include "core/errors.hpp"
#include "fem/bulk_data_cards.hpp"
#include "fem/deck_text.hpp"
#include "fem/fe_deck.hpp"
#include "fem/library_sections.hpp"

namespace fmbd::fem {
namespace {

const char* const kSupported =
    "GRID, CORD2R, CORD2C, CBAR, CBEAM, PBAR, PBEAM, PBARL, PBEAML, CROD, PROD, CONROD, CQUAD4, CTRIA3, PSHELL, MAT1, "
    "CONM2, RBE2, SPC, "
    "SPC1, ASET, ASET1, SET1";

// Why some common cards are refused (the rest get the general message).
std::string refusal_reason(const std::string& name) {
  if (name == "CTUBE" || name == "PTUBE")
    return "tubes are not read; give the tube's A and J on a PROD (CROD), or a PBARL/PBEAML TUBE (CBAR/CBEAM)";
  if (name == "PARAM")
    return "parameters are not read (units and mass scaling are the spec's; PARAM,WTMASS would change every mass); "
           "remove it";
  if (name == "CORD1R" || name == "CORD1C" || name == "CORD1S" || name == "CORD2S")
    return "only CORD2R and CORD2C coordinate systems are supported";
  if (name == "BAROR" || name == "BEAMOR") return "give each element its orientation vector or G0";
  return "";
}

// NASTRAN numbers: "1.5", "1.5E3", "1.5D3", and the exponent without E: "1.5+3", "-2.-4".
bool parse_real(const std::string& s0, double& v) {
  if (s0.empty()) return false;
  std::string s = upper_case(s0);
  std::replace(s.begin(), s.end(), 'D', 'E');
  if (s.find('E') == std::string::npos)
    for (size_t i = 1; i < s.size(); ++i)
      if ((s[i] == '+' || s[i] == '-') && s[i - 1] != 'E') {
        s.insert(i, "E");
        break;
      }
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v) && s.find_first_of("0123456789") != std::string::npos &&
         s.find("NAN") == std::string::npos && s.find("INF") == std::string::npos;
}

bool parse_integer(const std::string& s, long& v) {
  if (s.empty()) return false;
  size_t i = (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (i == s.size()) return false;
  for (size_t k = i; k < s.size(); ++k)
    if (!std::isdigit(static_cast<unsigned char>(s[k]))) return false;
  if (s.size() > 18) return false;
  v = std::stol(s);
  return true;
}

// Field access on one card, every message naming the file, line, card, id and field.
struct Fields {
  const BulkCard& c;
  bool blank(size_t i) const { return i >= c.fields.size() || c.fields[i].empty(); }
  const std::string& text(size_t i) const {
    static const std::string empty;
    return i < c.fields.size() ? c.fields[i] : empty;
  }
  [[noreturn]] void fail(size_t i, const std::string& what, const std::string& problem) const {
    throw InputError(msg(c.where_field(i, what), ": ", problem));
  }
  // Field i read by parse (parse_integer or parse_real), `kind` naming what it expects.
  template <class T>
  T parsed(size_t i, const std::string& what, bool (*parse)(const std::string&, T&), const char* kind) const {
    T v = 0;
    if (blank(i)) fail(i, what, msg("expected ", kind, ", found a blank field"));
    if (!parse(text(i), v)) fail(i, what, msg("expected ", kind, ", got '", text(i), "'"));
    return v;
  }
  long integer(size_t i, const std::string& what) const { return parsed(i, what, parse_integer, "an integer"); }
  long integer_or(size_t i, const std::string& what, long def) const { return blank(i) ? def : integer(i, what); }
  long id(size_t i, const std::string& what) const {
    const long v = integer(i, what);
    if (v <= 0) fail(i, what, msg("expected an id > 0, got ", v));
    return v;
  }
  double real(size_t i, const std::string& what) const { return parsed(i, what, parse_real, "a real number"); }
  double real_or(size_t i, const std::string& what, double def) const { return blank(i) ? def : real(i, what); }
  double positive(size_t i, const std::string& what) const {
    const double v = real(i, what);
    if (!(v > 0)) fail(i, what, msg("expected a value > 0, got ", text(i)));
    return v;
  }
  /// A field our model cannot represent unless blank or zero.
  void zero(size_t i, const std::string& what, const std::string& why) const {
    if (!blank(i) && real(i, what) != 0) fail(i, what, msg("expected blank or 0, got ", text(i), ": ", why));
  }
  /// Fields i, i + 1, ... to the card's end must be blank; `problem` says so.
  void blank_from(size_t i, const std::string& problem) const {
    for (; i < c.fields.size(); ++i)
      if (!blank(i)) fail(i, "extra", problem);
  }
  /// DOF components "123456" (each digit once) -> flags.
  std::array<bool, 6> components(size_t i, const std::string& what) const {
    std::array<bool, 6> f{};
    const std::string& s = text(i);
    if (s.empty()) fail(i, what, "expected components (digits 1-6), found a blank field");
    for (char ch : s) {
      if (ch < '1' || ch > '6' || f[ch - '1'])
        fail(i, what, msg("expected components as distinct digits 1-6 (e.g. 123456), got '", s, "'"));
      f[ch - '1'] = true;
    }
    return f;
  }
  /// Components that must be all six, 123456; `why` says so.
  void all_six(size_t i, const std::string& what, const std::string& why) const {
    const auto comp = components(i, what);
    if (std::find(comp.begin(), comp.end(), false) != comp.end())
      fail(i, what, msg("expected 123456 (", why, "), got '", text(i), "'"));
  }
  std::string upper_text(size_t i) const { return upper_case(text(i)); }
};

struct Coord {
  const BulkCard* card = nullptr;
  bool cylindrical = false;
  int state = 0;  // 0 unresolved, 1 resolving, 2 resolved
  Vec3 origin = Vec3::Zero();
  Mat3 R = Mat3::Identity();  // columns: the system's x, y, z in basic
};

class NastranReader {
 public:
  explicit NastranReader(const std::string& path) : path_(path), bulk_(read_bulk_data(path)) {}

  Model read() {
    sort_cards();
    model_.source = path_;
    read_grids();
    read_materials();
    read_elements();
    read_masses();
    read_rigid_links();
    read_constraints();
    read_sets();
    if (model_.beams.empty() && model_.shells.empty())
      throw InputError(msg(path_, ": no elements (expected CBAR, CBEAM, CROD, CONROD, CQUAD4 or CTRIA3 cards)"));
    return std::move(model_);
  }

 private:
  std::string path_;
  BulkData bulk_;
  Model model_;
  std::map<std::string, std::vector<const BulkCard*>> by_name_;
  std::map<long, const BulkCard*> grids_, props_, mats_, elements_;
  std::map<long, Coord> coords_;
  std::map<long, long> grid_cd_;  // GRID id -> CD
  std::map<long, int> index_;     // GRID id -> node index
  std::map<long, Material> materials_;

  // One table per id space; a second card with an id is refused naming both.
  void unique(std::map<long, const BulkCard*>& table, const BulkCard& c, const char* space) {
    const long id = Fields{c}.id(0, std::string(space) + " id");
    auto [it, fresh] = table.emplace(id, &c);
    if (!fresh)
      throw InputError(msg(c.where_field(0, std::string(space) + " id"), ": duplicate ", space, " id ", id,
                           " (also ", it->second->name, " at ", it->second->file, ":", it->second->line, ")"));
  }

  void sort_cards() {
    static const std::set<std::string> elements{"CBAR", "CBEAM", "CROD", "CONROD", "CQUAD4", "CTRIA3", "CONM2", "RBE2"};
    static const std::set<std::string> props{"PBAR", "PBEAM", "PBARL", "PBEAML", "PROD", "PSHELL"};
    static const std::set<std::string> others{"SPC", "SPC1", "ASET", "ASET1", "SET1"};
    for (const BulkCard& c : bulk_.cards) {
      if (c.name == "GRID") unique(grids_, c, "GRID");
      else if (c.name == "MAT1") unique(mats_, c, "material");
      else if (props.count(c.name)) unique(props_, c, "property");
      else if (elements.count(c.name)) unique(elements_, c, "element");
      else if (c.name == "CORD2R" || c.name == "CORD2C") {
        const long cid = Fields{c}.id(0, "CID");
        if (coords_.count(cid))
          throw InputError(msg(c.where_field(0, "CID"), ": duplicate coordinate system id ", cid, " (also at ",
                               coords_[cid].card->file, ":", coords_[cid].card->line, ")"));
        coords_[cid].card = &c;
        coords_[cid].cylindrical = c.name == "CORD2C";
      } else if (!others.count(c.name)) {
        const std::string why = refusal_reason(c.name);
        throw InputError(msg(c.where(), ": card ", c.name, " is not supported", why.empty() ? "" : ": " + why,
                             " (the cards read are ", kSupported, "; others are refused, never skipped)"));
      }
      by_name_[c.name].push_back(&c);
    }
  }

  const Coord& coord(long cid, const BulkCard& from, size_t field) {
    auto it = coords_.find(cid);
    if (it == coords_.end())
      Fields{from}.fail(field, "coordinate system", msg("coordinate system ", cid, " is not defined (no CORD2R or CORD2C ",
                                                        cid, ")"));
    Coord& s = it->second;
    if (s.state == 2) return s;
    if (s.state == 1)
      Fields{*s.card}.fail(1, "RID", msg("coordinate system ", cid, " is defined through itself (a RID cycle)"));
    s.state = 1;
    const Fields f{*s.card};
    const long rid = f.integer_or(1, "RID", 0);
    auto point = [&](size_t i, const char* name) {
      const Vec3 p(f.real_or(i, std::string(name) + "1", 0), f.real_or(i + 1, std::string(name) + "2", 0),
                   f.real_or(i + 2, std::string(name) + "3", 0));
      return to_basic(rid, p, *s.card, 1);
    };
    const Vec3 A = point(2, "A"), B = point(5, "B"), C = point(8, "C");
    const Vec3 z = B - A;
    const double scale = std::max({A.norm(), B.norm(), C.norm(), 1e-300});
    if (!(z.norm() > 1e-12 * scale)) f.fail(5, "B1", "point B coincides with the origin A; expected B on the z axis");
    const Vec3 ez = z.normalized();
    const Vec3 xc = (C - A) - ez * ez.dot(C - A);
    if (!(xc.norm() > 1e-12 * scale))
      f.fail(8, "C1", "point C lies on the z axis through A and B; expected C off that axis, in the x-z plane");
    const Vec3 ex = xc.normalized();
    s.origin = A;
    s.R.col(0) = ex;
    s.R.col(1) = ez.cross(ex);
    s.R.col(2) = ez;
    s.state = 2;
    return s;
  }

  // A point given in system cid (cylindrical: R, theta in degrees, Z) in basic.
  Vec3 to_basic(long cid, const Vec3& x, const BulkCard& from, size_t field) {
    if (cid == 0) return x;
    const Coord& s = coord(cid, from, field);
    Vec3 local = x;
    if (s.cylindrical) {
      const double t = x.y() * std::numbers::pi / 180.0;
      local = Vec3(x.x() * std::cos(t), x.x() * std::sin(t), x.z());
    }
    return s.origin + s.R * local;
  }

  // Axes of system cid at basic point p (cylindrical: radial, tangential, axial).
  Mat3 axes_at(long cid, const Vec3& p, const BulkCard& from, size_t field) {
    if (cid == 0) return Mat3::Identity();
    const Coord& s = coord(cid, from, field);
    if (!s.cylindrical) return s.R;
    const Vec3 l = s.R.transpose() * (p - s.origin);
    const double t = std::atan2(l.y(), l.x());
    Mat3 A;
    A.col(0) = s.R * Vec3(std::cos(t), std::sin(t), 0);
    A.col(1) = s.R * Vec3(-std::sin(t), std::cos(t), 0);
    A.col(2) = s.R.col(2);
    return A;
  }

  void read_grids() {
    if (grids_.empty()) throw InputError(msg(path_, ": no GRID cards"));
    for (const auto& [id, c] : grids_) {
      const Fields f{*c};
      const long cp = f.integer_or(1, "CP", 0);
      if (cp < 0) f.fail(1, "CP", msg("expected a coordinate system id >= 0, got ", cp));
      const Vec3 x(f.real_or(2, "X1", 0), f.real_or(3, "X2", 0), f.real_or(4, "X3", 0));
      const long cd = f.integer_or(5, "CD", 0);
      if (cd < 0) f.fail(5, "CD", msg("expected a coordinate system id >= 0, got ", cd));
      if (!f.blank(6)) f.fail(6, "PS", "permanent single-point constraints are not supported; expected blank (use "
                                       "SPC/SPC1 and select the set by the mode set's spc)");
      if (f.integer_or(7, "SEID", 0) != 0) f.fail(7, "SEID", "superelements are not supported; expected blank or 0");
      if (cd != 0) coord(cd, *c, 5);
      index_[id] = model_.add_node(to_basic(cp, x, *c, 1), id);
      grid_cd_[id] = cd;
    }
  }

  int node(const Fields& f, size_t i, const std::string& what) {
    const long id = f.id(i, what);
    auto it = index_.find(id);
    if (it == index_.end()) f.fail(i, what, msg("GRID ", id, " is not defined"));
    return it->second;
  }

  Mat3 cd_axes(int node) {
    const long id = model_.node_tags[node];
    const long cd = grid_cd_.at(id);
    return axes_at(cd, model_.nodes[node], *grids_.at(id), 5);
  }

  void read_materials() {
    for (const auto& [id, c] : mats_) {
      const Fields f{*c};
      Material m;
      m.name = msg("MAT1 ", id);
      const bool hasE = !f.blank(1), hasG = !f.blank(2), hasNu = !f.blank(3);
      if (hasE + hasG + hasNu < 2) f.fail(1, "E", "expected two of E, G and NU");
      if (hasE) m.E = f.positive(1, "E");
      if (hasNu) m.nu = f.real(3, "NU");
      if (hasE && hasNu) {
        if (hasG) {
          const double G = f.positive(2, "G");
          if (std::abs(G - m.G()) > 1e-6 * G)
            f.fail(2, "G", msg("expected G = E / (2 (1 + NU)) = ", m.G(), " (our material is isotropic), got ", G));
        }
      } else if (hasE) {
        m.nu = m.E / (2 * f.positive(2, "G")) - 1;
      } else {
        m.E = 2 * f.positive(2, "G") * (1 + m.nu);
      }
      if (!(m.nu > -1 && m.nu < 0.5)) f.fail(3, "NU", msg("expected -1 < NU < 0.5, got ", m.nu));
      if (f.blank(4)) f.fail(4, "RHO", "expected the mass density, found a blank field");
      m.rho = f.positive(4, "RHO");
      materials_[id] = m;
    }
  }

  const Material& material(const Fields& f, size_t i) {
    const long mid = f.id(i, "MID");
    auto it = materials_.find(mid);
    if (it == materials_.end()) f.fail(i, "MID", msg("material ", mid, " is not defined (no MAT1 ", mid, ")"));
    return it->second;
  }

  const BulkCard& property(const Fields& f, size_t i, long pid, std::initializer_list<const char*> kinds) {
    auto it = props_.find(pid);
    std::string list;
    for (const char* k : kinds) list += (list.empty() ? "" : " or ") + std::string(k);
    if (it == props_.end()) f.fail(i, "PID", msg("property ", pid, " is not defined (expected ", list, " ", pid, ")"));
    for (const char* k : kinds)
      if (it->second->name == k) return *it->second;
    f.fail(i, "PID", msg("property ", pid, " is a ", it->second->name, "; expected ", list, " for a ", f.c.name));
  }

  // Timoshenko when both factors are > 0, Euler-Bernoulli when both are 0.
  static void shear_factors(const Fields& f, size_t i, double k1, double k2, BeamSection& s) {
    if (k1 > 0 && k2 > 0) {
      s.theory = BeamTheory::Timoshenko;
      s.ky = k1;
      s.kz = k2;
    } else if (k1 == 0 && k2 == 0) {
      s.theory = BeamTheory::EulerBernoulli;
    } else {
      f.fail(i, "K1", msg("expected K1 and K2 both > 0 (shear flexible) or both 0 / blank (rigid in shear), got ",
                          k1, " and ", k2, "; our beam uses one theory in both planes"));
    }
  }

  BeamSection pbar(const Fields& f) {
    BeamSection s;
    s.A = f.positive(2, "A");
    s.Iz = f.positive(3, "I1");
    s.Iy = f.positive(4, "I2");
    s.J = f.positive(5, "J");
    f.zero(6, "NSM", "non-structural mass is not supported (add it as CONM2 masses)");
    f.zero(18, "I12", "our beam takes principal section axes");
    f.blank_from(19, "expected no fields after I12");
    shear_factors(f, 16, f.real_or(16, "K1", 0), f.real_or(17, "K2", 0), s);
    s.shape = "general";
    return s;
  }

  static bool is_so(const std::string& s) { return s == "YES" || s == "YESA" || s == "NO"; }

  BeamSection pbeam(const Fields& f) {
    BeamSection s;
    s.A = f.positive(2, "A");
    s.Iz = f.positive(3, "I1");
    s.Iy = f.positive(4, "I2");
    f.zero(5, "I12", "our beam takes principal section axes");
    s.J = f.positive(6, "J");
    f.zero(7, "NSM", "non-structural mass is not supported (add it as CONM2 masses)");
    const size_t n = f.c.fields.size();
    size_t p = 8;
    if (p < n && !is_so(f.upper_text(p))) p += 8;  // end A's stress recovery points (not used)
    static const char* names[] = {"A", "I1", "I2", "I12", "J", "NSM"};
    const double endA[] = {s.A, s.Iz, s.Iy, 0, s.J, 0};
    while (p < n && is_so(f.upper_text(p))) {
      for (int k = 0; k < 6; ++k)
        if (!f.blank(p + 2 + k) && f.real(p + 2 + k, names[k]) != endA[k])
          f.fail(p + 2 + k, names[k], msg("a tapered PBEAM is not supported; expected blank or end A's value ",
                                          endA[k], " at every station"));
      p += f.upper_text(p) == "YES" ? 16 : 8;
    }
    double k1 = 1.0, k2 = 1.0;
    if (p < n) {
      k1 = f.real_or(p, "K1", 1.0);
      k2 = f.real_or(p + 1, "K2", 1.0);
      static const char* rest[] = {"S1", "S2", "NSI(A)", "NSI(B)", "CW(A)", "CW(B)", "M1(A)", "M2(A)", "M1(B)",
                                   "M2(B)", "N1(A)", "N2(A)", "N1(B)", "N2(B)"};
      for (int k = 0; k < 14; ++k)
        f.zero(p + 2 + k, rest[k], "shear relief, non-structural inertia, warping and centre offsets are not supported");
      f.blank_from(p + 16, "expected no fields after N2(B)");
    }
    shear_factors(f, p, k1, k2, s);
    return s;
  }

  // PBARL (beam = false) or PBEAML: TYPE and constant DIMi.
  BeamSection library(const Fields& f, double nu, bool beam) {
    const std::string group = f.upper_text(2);
    if (!group.empty() && group != "MSCBML0")
      f.fail(2, "GROUP", msg("expected blank or MSCBML0, got '", f.text(2), "'"));
    const std::string type = f.upper_text(3);
    const int n = nastran_library_dimensions(type);
    if (n == 0)
      f.fail(3, "TYPE", msg("section type '", f.text(3), "' is not supported (expected TUBE, ROD, BAR, BOX or I)"));
    std::vector<double> dim;
    for (int k = 0; k < n; ++k) dim.push_back(f.positive(8 + k, msg("DIM", k + 1)));
    f.zero(8 + n, "NSM", "non-structural mass is not supported (add it as CONM2 masses)");
    size_t p = 8 + n + 1;
    const size_t size = f.c.fields.size();
    if (!beam) f.blank_from(p, "expected no fields after NSM");
    while (beam && p < size) {  // further stations: SO, X/XB, DIMi, NSM; constant sections only
      bool any = false;
      for (size_t i = p; i < p + n + 3 && i < size; ++i) any = any || !f.blank(i);
      if (!any) break;
      for (int k = 0; k < n; ++k)
        if (!f.blank(p + 2 + k) && f.real(p + 2 + k, msg("DIM", k + 1)) != dim[k])
          f.fail(p + 2 + k, msg("DIM", k + 1), msg("a tapered PBEAML is not supported; expected blank or end A's ",
                                                   dim[k]));
      f.zero(p + 2 + n, "NSM", "non-structural mass is not supported");
      p += n + 3;
    }
    BeamSection s;
    try {
      s = nastran_library_section(type, dim, nu);
    } catch (const InputError& e) {
      f.fail(8, "DIM1", e.what());
    }
    s.theory = BeamTheory::Timoshenko;
    return s;
  }

  struct BeamProperty {
    Material material;
    BeamSection section;
  };
  std::map<long, BeamProperty> beam_props_;

  const BeamProperty& beam_property(const Fields& ef, size_t i, long pid, bool cbeam) {
    auto it = beam_props_.find(pid);
    if (it != beam_props_.end()) return it->second;
    const BulkCard& pc = cbeam ? property(ef, i, pid, {"PBEAM", "PBEAML"}) : property(ef, i, pid, {"PBAR", "PBARL"});
    const Fields f{pc};
    BeamProperty bp;
    bp.material = material(f, 1);
    if (pc.name == "PBAR") bp.section = pbar(f);
    else if (pc.name == "PBEAM") bp.section = pbeam(f);
    else bp.section = library(f, bp.material.nu, pc.name == "PBEAML");
    return beam_props_[pid] = bp;
  }

  // A, J, NSM from fields i, i+1, i+3 of a PROD (i = 2) or CONROD (i = 4);
  // field i+2, C, the stress recovery coefficient, is not used (no stresses).
  static RodSection rod_section(const Fields& f, size_t i) {
    RodSection s;
    s.A = f.positive(i, "A");
    s.J = f.real_or(i + 1, "J", 0);
    if (s.J < 0) f.fail(i + 1, "J", msg("expected a torsion constant >= 0 or blank, got ", f.text(i + 1)));
    s.nsm = f.real_or(i + 3, "NSM", 0);
    if (s.nsm < 0) f.fail(i + 3, "NSM", msg("expected a non-structural mass per length >= 0 or blank, got ",
                                            f.text(i + 3)));
    f.blank_from(i + 4, "expected no fields after NSM");
    return s;
  }

  int add_rod_set(const std::string& name, const Material& m, const RodSection& s) {
    model_.sets.push_back(ElementSet{.name = name, .kind = SetKind::Rod, .material = m, .rod = s});
    return static_cast<int>(model_.sets.size()) - 1;
  }

  // CROD (EID PID G1 G2) with PROD (PID MID A J C NSM), or CONROD (EID G1 G2
  // MID A J C NSM): CONRODs of one material and section share a set.
  void read_rod(const Fields& f, long eid, std::map<long, int>& prod_sets,
                std::map<std::pair<long, std::array<double, 3>>, int>& conrod_sets) {
    const bool conrod = f.c.name == "CONROD";
    const size_t g = conrod ? 1 : 2;
    const int a = node(f, g, "G1"), b = node(f, g + 1, "G2");
    if (a == b) f.fail(g + 1, "G2", "G1 and G2 are the same grid");
    int set = -1;
    if (conrod) {
      const Material& m = material(f, 3);
      const RodSection s = rod_section(f, 4);
      const auto key = std::make_pair(f.id(3, "MID"), std::array<double, 3>{s.A, s.J, s.nsm});
      auto it = conrod_sets.find(key);
      if (it == conrod_sets.end()) it = conrod_sets.emplace(key, add_rod_set(msg("CONROD ", eid), m, s)).first;
      set = it->second;
    } else {
      f.blank_from(4, "expected no fields after G2");
      const long pid = f.integer_or(1, "PID", eid);
      auto it = prod_sets.find(pid);
      if (it == prod_sets.end()) {
        const Fields p{property(f, 1, pid, {"PROD"})};
        it = prod_sets.emplace(pid, add_rod_set(msg("PID ", pid), material(p, 1), rod_section(p, 2))).first;
      }
      set = it->second;
    }
    model_.beams.push_back(BeamElement{set, {a, b}, eid});
  }

  void read_elements() {
    std::map<std::pair<long, std::array<double, 3>>, int> beam_sets;  // (PID, unit v) -> set
    std::map<long, int> orientations;                                // PID -> sets made so far
    std::map<long, int> shell_sets, prod_sets;
    std::map<std::pair<long, std::array<double, 3>>, int> conrod_sets;  // (MID, A J NSM) -> set
    for (const auto& [eid, c] : elements_) {
      const Fields f{*c};
      if (c->name == "CROD" || c->name == "CONROD") {
        read_rod(f, eid, prod_sets, conrod_sets);
      } else if (c->name == "CBAR" || c->name == "CBEAM") {
        const bool cbeam = c->name == "CBEAM";
        const long pid = f.integer_or(1, "PID", eid);
        const BeamProperty& bp = beam_property(f, 1, pid, cbeam);
        const int a = node(f, 2, "GA"), b = node(f, 3, "GB");
        if (a == b) f.fail(3, "GB", "GA and GB are the same grid");
        Vec3 v;
        long g0 = 0;
        if (!f.blank(4) && f.blank(5) && f.blank(6) && parse_integer(f.text(4), g0)) {
          const int n0 = node(f, 4, "G0");
          v = model_.nodes[n0] - model_.nodes[a];
        } else {
          if (f.blank(4) && f.blank(5) && f.blank(6))
            f.fail(4, "X1", "no orientation vector; expected X1, X2, X3 or G0 (BAROR / BEAMOR are not supported)");
          v = Vec3(f.real_or(4, "X1", 0), f.real_or(5, "X2", 0), f.real_or(6, "X3", 0));
          const std::string offt = f.upper_text(7);
          double bit = 0;
          if (cbeam && !offt.empty() && parse_real(offt, bit))
            f.fail(7, "BIT", "warping (BIT) is not supported; expected blank or OFFT");
          if (!offt.empty() && (offt.size() != 3 || (offt[0] != 'G' && offt[0] != 'B')))
            f.fail(7, "OFFT", msg("expected blank or a 3-letter code starting with G or B (e.g. GGG, BGG), got '",
                                  f.text(7), "'"));
          if (offt.empty() || offt[0] == 'G') v = cd_axes(a) * v;
        }
        if (!(v.norm() > 0)) f.fail(4, "X1", "the orientation vector is zero");
        const char* pins = "pin flags (released DOFs) are not supported";
        if (!f.blank(8)) f.fail(8, "PA", msg("expected blank, got '", f.text(8), "': ", pins));
        if (!f.blank(9)) f.fail(9, "PB", msg("expected blank, got '", f.text(9), "': ", pins));
        static const char* w[] = {"W1A", "W2A", "W3A", "W1B", "W2B", "W3B"};
        for (int k = 0; k < 6; ++k) f.zero(10 + k, w[k], "element offsets are not supported");
        if (cbeam) {
          if (!f.blank(16)) f.fail(16, "SA", "scalar points for warping are not supported; expected blank");
          if (!f.blank(17)) f.fail(17, "SB", "scalar points for warping are not supported; expected blank");
        }
        f.blank_from(cbeam ? 18 : 16, "expected no further fields");
        const Vec3 u = v.normalized();
        const auto key = std::make_pair(pid, std::array<double, 3>{u.x(), u.y(), u.z()});
        auto it = beam_sets.find(key);
        if (it == beam_sets.end()) {
          const int k = orientations[pid]++;
          ElementSet es{.name = k == 0 ? msg("PID ", pid) : msg("PID ", pid, " v", k + 1), .kind = SetKind::Beam,
                        .material = bp.material, .beam = bp.section};
          es.beam.orientation = u;
          it = beam_sets.emplace(key, static_cast<int>(model_.sets.size())).first;
          model_.sets.push_back(es);
        }
        model_.beams.push_back(BeamElement{it->second, {a, b}, eid});
      } else if (c->name == "CQUAD4" || c->name == "CTRIA3") {
        const int nn = c->name == "CQUAD4" ? 4 : 3;
        const long pid = f.integer_or(1, "PID", eid);
        auto it = shell_sets.find(pid);
        if (it == shell_sets.end()) {
          const Fields p{property(f, 1, pid, {"PSHELL"})};
          const ElementSet es{.name = msg("PID ", pid), .kind = SetKind::Shell, .material = material(p, 1),
                              .shell = {.thickness = p.positive(2, "T")}};
          if (p.blank(3))
            p.fail(3, "MID2", "blank MID2 makes a membrane without bending stiffness, which our shells cannot be; "
                              "expected MID2 = MID1");
          if (p.integer(3, "MID2") != p.integer(1, "MID1"))
            p.fail(3, "MID2", msg("expected MID2 = MID1 (", p.text(1), "), got ", p.text(3),
                                  ": our shells take one isotropic material"));
          if (!p.blank(4) && p.real(4, "12I/T**3") != 1.0)
            p.fail(4, "12I/T**3", msg("expected blank or 1.0 (a homogeneous plate), got ", p.text(4)));
          if (!p.blank(5) && p.integer(5, "MID3") != p.integer(1, "MID1"))
            p.fail(5, "MID3", msg("expected blank or MID3 = MID1, got ", p.text(5)));
          p.zero(7, "NSM", "non-structural mass is not supported (add it as CONM2 masses)");
          if (!p.blank(10)) p.fail(10, "MID4", "membrane-bending coupling is not supported; expected blank");
          // TS/T and Z1, Z2 (transverse shear ratio, stress fibres): our MITC4/DKT take their own.
          it = shell_sets.emplace(pid, static_cast<int>(model_.sets.size())).first;
          model_.sets.push_back(es);
        }
        ShellElement se{.set = it->second, .num_nodes = nn, .tag = eid};
        for (int k = 0; k < nn; ++k) se.nodes[k] = node(f, 2 + k, msg("G", k + 1));
        const size_t zoffs = nn == 4 ? 7 : 6;
        f.zero(zoffs, "ZOFFS", "offset shells are not supported");
        const size_t t0 = nn == 4 ? 10 : 11;
        for (int k = 0; k < nn; ++k)
          if (!f.blank(t0 + k)) f.fail(t0 + k, msg("T", k + 1), "corner thicknesses are not supported; expected blank "
                                                                "(the PSHELL T is used)");
        model_.shells.push_back(se);
      }
    }
  }

  void read_masses() {
    for (const BulkCard* c : by_name_["CONM2"]) {
      const Fields f{*c};
      const long eid = f.id(0, "EID");
      PointMass pm{.name = msg("CONM2 ", eid), .node = node(f, 1, "G")};
      const long cid = f.integer_or(2, "CID", 0);
      if (cid < -1) f.fail(2, "CID", msg("expected -1, 0 or a coordinate system id, got ", cid));
      const double m = f.positive(3, "M");
      Vec3 x(f.real_or(4, "X1", 0), f.real_or(5, "X2", 0), f.real_or(6, "X3", 0));
      double I[6];
      static const char* names[] = {"I11", "I21", "I22", "I31", "I32", "I33"};
      for (int k = 0; k < 6; ++k) I[k] = f.real_or(8 + k, names[k], 0);
      Mat3 Ic;
      Ic << I[0], -I[1], -I[3], -I[1], I[2], -I[4], -I[3], -I[4], I[5];
      Vec3 offset = x;
      if (cid == -1) {
        offset = x - model_.nodes[pm.node];
      } else if (cid > 0) {
        const Mat3 A = axes_at(cid, model_.nodes[pm.node], *c, 2);
        offset = A * x;
        Ic = A * Ic * A.transpose();
      }
      try {
        pm.M = point_mass_matrix(m, Ic, offset);
      } catch (const InputError& e) {
        f.fail(8, "I11", e.what());
      }
      model_.masses.push_back(pm);
    }
  }

  // Grid ids from fields [first, end) with "G1 THRU G2" ranges; a range keeps the grids that exist.
  std::vector<int> grid_list(const Fields& f, size_t first, const std::string& what, bool stop_at_real = false) {
    std::vector<int> out;
    const size_t n = f.c.fields.size();
    for (size_t i = first; i < n; ++i) {
      if (f.blank(i)) continue;
      const std::string u = f.upper_text(i);
      if (u == "THRU") {
        if (out.empty() || i + 1 >= n || f.blank(i + 1)) f.fail(i, what, "THRU needs a grid id on each side");
        const long lo = model_.node_tags[out.back()], hi = f.id(i + 1, what);
        if (hi < lo) f.fail(i + 1, what, msg("expected the end of the THRU range >= ", lo, ", got ", hi));
        for (auto it = grids_.upper_bound(lo); it != grids_.end() && it->first <= hi; ++it)
          out.push_back(index_.at(it->first));
        ++i;
        continue;
      }
      long id = 0;
      if (stop_at_real && !parse_integer(f.text(i), id)) {
        double r = 0;
        if (parse_real(f.text(i), r) && i == n - 1) break;  // RBE2 ALPHA (thermal; not used)
      }
      out.push_back(node(f, i, what));
    }
    return out;
  }

  void read_rigid_links() {
    for (const BulkCard* c : by_name_["RBE2"]) {
      const Fields f{*c};
      RigidLink link{.name = msg("RBE2 ", f.id(0, "EID")), .reference = node(f, 1, "GN")};
      f.all_six(2, "CM", "our rigid links tie all six DOFs");
      link.dependents = grid_list(f, 3, "GM", true);
      std::sort(link.dependents.begin(), link.dependents.end());
      link.dependents.erase(std::unique(link.dependents.begin(), link.dependents.end()), link.dependents.end());
      if (link.dependents.empty()) f.fail(3, "GM1", "expected at least one dependent grid");
      if (std::binary_search(link.dependents.begin(), link.dependents.end(), link.reference))
        f.fail(3, "GM", msg("the independent grid GN ", f.text(1), " is also listed as dependent"));
      model_.rigid_links.push_back(link);
    }
  }

  void add_spc(long sid, int node, const std::array<bool, 6>& comp) {
    auto& set = model_.spc_sets[msg(sid)];
    for (auto& s : set)
      if (s.node == node) {
        for (int k = 0; k < 6; ++k) s.fixed[k] = s.fixed[k] || comp[k];
        return;
      }
    set.push_back(NodeSpc{node, cd_axes(node), comp});
  }

  void read_constraints() {
    for (const BulkCard* c : by_name_["SPC"]) {
      const Fields f{*c};
      const long sid = f.id(0, "SID");
      for (size_t i = 1; i + 1 < 7; i += 3) {
        if (f.blank(i) && i > 1) continue;
        const int n = node(f, i, msg("G", i / 3 + 1));
        const auto comp = f.components(i + 1, msg("C", i / 3 + 1));
        f.zero(i + 2, msg("D", i / 3 + 1), "enforced displacements are not supported (modes take D = 0)");
        add_spc(sid, n, comp);
      }
    }
    for (const BulkCard* c : by_name_["SPC1"]) {
      const Fields f{*c};
      const long sid = f.id(0, "SID");
      const auto comp = f.components(1, "C");
      const auto nodes = grid_list(f, 2, "G");
      if (nodes.empty()) f.fail(2, "G1", "expected at least one grid");
      for (int n : nodes) add_spc(sid, n, comp);
    }
  }

  void read_sets() {
    std::vector<int> aset;
    const char* interface_dofs = "an interface is a node with all six DOFs";
    for (const BulkCard* c : by_name_["ASET"]) {
      const Fields f{*c};
      for (size_t i = 0; i < 8; i += 2) {
        if (f.blank(i) && i > 0) continue;
        aset.push_back(node(f, i, msg("ID", i / 2 + 1)));
        f.all_six(i + 1, "C", interface_dofs);
      }
    }
    for (const BulkCard* c : by_name_["ASET1"]) {
      const Fields f{*c};
      f.all_six(0, "C", interface_dofs);
      const auto nodes = grid_list(f, 1, "G");
      aset.insert(aset.end(), nodes.begin(), nodes.end());
    }
    if (!aset.empty()) {
      std::sort(aset.begin(), aset.end());
      aset.erase(std::unique(aset.begin(), aset.end()), aset.end());
      model_.node_sets["ASET"] = aset;
    }
    std::set<long> sids;
    for (const BulkCard* c : by_name_["SET1"]) {
      const Fields f{*c};
      const long sid = f.id(0, "SID");
      if (!sids.insert(sid).second) f.fail(0, "SID", msg("duplicate SET1 id ", sid));
      if (f.upper_text(1) == "SKIN") f.fail(1, "G1", "SKIN sets are not supported; expected grid ids");
      auto nodes = grid_list(f, 1, "G");
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
      if (nodes.empty()) f.fail(1, "G1", "expected at least one grid");
      model_.node_sets[msg("SET1 ", sid)] = nodes;
    }
  }

};

}  // namespace

Model read_nastran_deck(const std::string& path) { return NastranReader(path).read(); }

}  // namespace fmbd::fem
