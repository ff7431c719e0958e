// read_abaqus_deck: Abaqus / CalculiX input -> fem::Model (the keywords and
// their mapping are listed in fem/fe_deck.hpp).
//
// The text is first cut into keyword blocks (a keyword line, its parameters,
// its data lines; "**" comments; a line ending with a comma continues on the
// next); the blocks are then read in an order that lets a section name a
// material defined after it, as Abaqus allows.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/validate.hpp"
#include "fem/deck_text.hpp"
#include "fem/fe_deck.hpp"
#include "fem/library_sections.hpp"

namespace fmbd::fem {
namespace {

const char* const kKeywords =
    "*HEADING, *NODE, *ELEMENT, *NSET, *ELSET, *BEAM SECTION, *SHELL SECTION, *MATERIAL, *ELASTIC, *DENSITY, *MASS, "
    "*ROTARY INERTIA, *RIGID BODY (and *STEP ... *END STEP, not read)";

// Keyword names compare without blanks: "*Beam Section" = "*BEAMSECTION".
std::string squeeze(const std::string& s) {
  std::string out;
  for (char c : upper_case(s))
    if (!std::isspace(static_cast<unsigned char>(c))) out += c;
  return out;
}

// s as a whole integer (std::stol's syntax, in range).
bool parse_integer(const std::string& s, long& v) {
  size_t pos = 0;
  try {
    v = std::stol(s, &pos);
  } catch (const std::exception&) {
    return false;
  }
  return pos == s.size() && !s.empty();
}

struct DataLine {
  std::vector<std::string> fields;
  int line = 0;
};

struct Block {
  std::string keyword;                        ///< as written, e.g. "*Beam Section"
  std::string key;                            ///< squeezed upper case, e.g. "*BEAMSECTION"
  std::map<std::string, std::string> params;  ///< squeezed upper-case name -> value as written ("" for a flag)
  int line = 0;
  std::vector<DataLine> data;
};

class AbaqusReader {
 public:
  explicit AbaqusReader(const std::string& path) : path_(path) {}

  Model read() {
    cut(core::read_text_file(path_, "Abaqus input"));
    model_.source = path_;
    // Model data in dependency order; each block is checked for its parameters.
    for (const Block& b : blocks_)
      if (b.key == "*NODE") nodes(b);
    if (index_.empty()) throw InputError(msg(path_, ": no *NODE data"));
    for (const Block& b : blocks_)
      if (b.key == "*ELEMENT") elements(b);
    nset_ids_ = pending_nset_;
    for (const Block& b : blocks_) {
      if (b.key == "*NSET") id_set(b, "NSET", nset_ids_, [&](long id) { return index_.count(id) > 0; });
      else if (b.key == "*ELSET") id_set(b, "ELSET", elsets_, [&](long id) { return elements_.count(id) > 0; });
    }
    finish_nsets();
    materials();
    for (const Block& b : blocks_) {
      if (b.key == "*BEAMSECTION") beam_section(b);
      else if (b.key == "*SHELLSECTION") shell_section(b);
      else if (b.key == "*MASS") mass(b);
      else if (b.key == "*ROTARYINERTIA") rotary_inertia(b);
      else if (b.key == "*RIGIDBODY") rigid_body(b);
    }
    for (const auto& [eid, e] : elements_) {
      const bool point = e.type == "MASS" || e.type == "ROTARYI";
      if (!e.used)
        throw InputError(msg(path_, ":", e.line, ": element ", eid, " (TYPE=", e.type, ") has no ",
                             point ? (e.type == "MASS" ? "*MASS" : "*ROTARY INERTIA")
                                   : (e.type == "B31" ? "*BEAM SECTION" : "*SHELL SECTION"),
                             " through any of its element sets; expected every element to have its property"));
    }
    std::sort(model_.beams.begin(), model_.beams.end(), [](auto& a, auto& b) { return a.tag < b.tag; });
    std::sort(model_.shells.begin(), model_.shells.end(), [](auto& a, auto& b) { return a.tag < b.tag; });
    if (model_.beams.empty() && model_.shells.empty())
      throw InputError(msg(path_, ": no beam or shell elements (expected *ELEMENT, TYPE=B31, S4, S4R or S3)"));
    for (const auto& [name, nodes] : nsets_) {
      auto& spc = model_.spc_sets[name];
      for (int n : nodes) spc.push_back(NodeSpc{.node = n, .fixed = {true, true, true, true, true, true}});
    }
    model_.node_sets = nsets_;
    return std::move(model_);
  }

 private:
  std::string path_;
  std::vector<Block> blocks_;
  Model model_;
  std::map<long, int> index_;  // node id -> index

  struct Element {
    std::string type;
    std::vector<int> nodes;
    int line = 0;
    bool used = false;
  };
  std::map<long, Element> elements_;
  std::map<std::string, std::vector<int>> nsets_;   // sorted unique node indices
  std::map<std::string, std::vector<long>> elsets_;  // element ids
  std::map<std::string, Material> materials_;
  std::map<std::string, int> material_lines_;

  std::string where(int line) const { return msg(path_, ":", line); }
  [[noreturn]] void fail(const Block& b, int line, const std::string& what) const {
    throw InputError(msg(where(line), ": ", b.keyword, ": ", what));
  }

  void cut(const std::string& text) {
    std::istringstream in(text);
    std::string l;
    int ln = 0;
    bool in_step = false, continue_keyword = false, continue_data = false;
    int step_line = 0;
    while (std::getline(in, l)) {
      ++ln;
      if (!l.empty() && l.back() == '\r') l.pop_back();
      const std::string t = trim_blanks(l);
      if (t.empty() || t.rfind("**", 0) == 0) continue;
      if (continue_keyword) {  // the keyword line's parameters go on
        add_params(blocks_.back(), t, ln);
        continue_keyword = !t.empty() && t.back() == ',';
        continue;
      }
      if (t[0] == '*') {
        const std::string head = trim_blanks(t.substr(0, t.find(',')));
        const std::string key = squeeze(head);
        if (in_step) {
          if (key == "*ENDSTEP") in_step = false;
          continue;
        }
        if (key == "*STEP") {
          in_step = true;
          step_line = ln;
          continue;
        }
        Block b;
        b.keyword = head;
        b.key = key;
        b.line = ln;
        static const std::set<std::string> known{"*HEADING", "*NODE", "*ELEMENT", "*NSET", "*ELSET",
                                                 "*BEAMSECTION", "*SHELLSECTION", "*MATERIAL", "*ELASTIC",
                                                 "*DENSITY", "*MASS", "*ROTARYINERTIA", "*RIGIDBODY"};
        if (!known.count(key))
          throw InputError(msg(where(ln), ": keyword ", head, " is not supported (the keywords read are ", kKeywords,
                               "; others are refused, never skipped)"));
        const size_t comma = t.find(',');
        blocks_.push_back(b);
        if (comma != std::string::npos) add_params(blocks_.back(), t.substr(comma + 1), ln);
        continue_keyword = t.back() == ',';
        continue_data = false;
        continue;
      }
      if (in_step) continue;
      if (blocks_.empty()) throw InputError(msg(where(ln), ": data line before any keyword"));
      Block& b = blocks_.back();
      if (b.key == "*HEADING") continue;  // the title
      auto fields = split_commas(t);
      if (continue_data) {
        auto& last = b.data.back().fields;
        last.pop_back();  // the empty field after the trailing comma
        last.insert(last.end(), fields.begin(), fields.end());
      } else {
        b.data.push_back({fields, ln});
      }
      continue_data = t.back() == ',';
    }
    if (in_step) throw InputError(msg(where(step_line), ": *STEP without *END STEP"));
  }

  void add_params(Block& b, const std::string& text, int ln) {
    for (const std::string& p : split_commas(text)) {
      if (p.empty()) continue;
      const size_t eq = p.find('=');
      const std::string name = squeeze(p.substr(0, eq));
      const std::string value = eq == std::string::npos ? "" : trim_blanks(p.substr(eq + 1));
      if (b.params.count(name)) throw InputError(msg(where(ln), ": ", b.keyword, ": parameter ", name, " given twice"));
      b.params[name] = value;
    }
  }

  void only(const Block& b, std::initializer_list<const char*> allowed) const {
    for (const auto& [name, value] : b.params) {
      if (std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return name == a; })) continue;
      const std::string list = join_names(allowed);
      fail(b, b.line, msg("parameter ", name, " is not supported (expected ", list.empty() ? "none" : list, ")"));
    }
  }
  std::string param(const Block& b, const char* name, bool required) const {
    auto it = b.params.find(name);
    if (it == b.params.end() || it->second.empty()) {
      if (required) fail(b, b.line, msg("missing parameter ", name, "="));
      return "";
    }
    return it->second;
  }

  double number(const Block& b, const DataLine& d, size_t i, const std::string& what) const {
    if (i >= d.fields.size() || d.fields[i].empty())
      fail(b, d.line, msg(what, " (data field ", i + 1, "): expected a number, found none"));
    const std::string& s = d.fields[i];
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v))
      fail(b, d.line, msg(what, " (data field ", i + 1, "): expected a number, got '", s, "'"));
    return v;
  }
  long integer(const Block& b, const DataLine& d, size_t i, const std::string& what) const {
    if (i >= d.fields.size() || d.fields[i].empty())
      fail(b, d.line, msg(what, " (data field ", i + 1, "): expected an integer, found none"));
    long v = 0;
    if (!parse_integer(d.fields[i], v))
      fail(b, d.line, msg(what, " (data field ", i + 1, "): expected an integer, got '", d.fields[i], "'"));
    return v;
  }
  void no_more(const Block& b, const DataLine& d, size_t n) const {
    for (size_t i = n; i < d.fields.size(); ++i)
      if (!d.fields[i].empty())
        fail(b, d.line, msg("expected ", n, " data fields, got ", d.fields.size(), " ('", d.fields[i], "' is extra)"));
  }
  int node(const Block& b, const DataLine& d, size_t i, const std::string& what) const {
    const long id = integer(b, d, i, what);
    auto it = index_.find(id);
    if (it == index_.end()) fail(b, d.line, msg(what, ": node ", id, " is not defined by *NODE"));
    return it->second;
  }

  void nodes(const Block& b) {
    only(b, {"NSET", "SYSTEM"});
    if (b.params.count("SYSTEM") && upper_case(b.params.at("SYSTEM")) != "R")
      fail(b, b.line, msg("SYSTEM=", b.params.at("SYSTEM"), " is not supported; expected rectangular coordinates (R)"));
    std::vector<std::pair<long, Vec3>> read;
    for (const DataLine& d : b.data) {
      const long id = integer(b, d, 0, "node number");
      if (id <= 0) fail(b, d.line, msg("expected a node number > 0, got ", id));
      if (d.fields.size() < 3) fail(b, d.line, "expected a node number and 2 or 3 coordinates");
      no_more(b, d, 4);
      const Vec3 x(number(b, d, 1, "x"), number(b, d, 2, "y"), d.fields.size() > 3 ? number(b, d, 3, "z") : 0.0);
      read.emplace_back(id, x);
      if (!pending_.emplace(id, std::make_pair(x, d.line)).second)
        fail(b, d.line, msg("duplicate node number ", id, " (also at line ", pending_[id].second, ")"));
    }
    // Node indices follow ascending numbers: rebuilt from all *NODE blocks read so far.
    model_.nodes.clear();
    model_.node_tags.clear();
    index_.clear();
    for (const auto& [id, xl] : pending_) index_[id] = model_.add_node(xl.first, id);
    if (const std::string set = upper_case(param(b, "NSET", false)); !set.empty())
      for (const auto& r : read) pending_nset_[set].push_back(r.first);
  }
  std::map<long, std::pair<Vec3, int>> pending_;
  std::map<std::string, std::vector<long>> pending_nset_;  // *NODE, NSET= (ids, resolved after all nodes)

  void elements(const Block& b) {
    only(b, {"TYPE", "ELSET"});
    const std::string type = upper_case(param(b, "TYPE", true));
    static const std::map<std::string, int> counts{{"B31", 2}, {"S4", 4}, {"S4R", 4}, {"S3", 3},
                                                   {"MASS", 1}, {"ROTARYI", 1}};
    auto it = counts.find(type);
    if (it == counts.end())
      fail(b, b.line, msg("element TYPE=", param(b, "TYPE", true),
                          " is not supported (expected B31, S4, S4R, S3, MASS or ROTARYI)"));
    const std::string set = upper_case(param(b, "ELSET", false));
    for (const DataLine& d : b.data) {
      const long eid = integer(b, d, 0, "element number");
      if (eid <= 0) fail(b, d.line, msg("expected an element number > 0, got ", eid));
      if (d.fields.size() != static_cast<size_t>(it->second) + 1)
        fail(b, d.line, msg("element ", eid, " (", type, "): expected ", it->second, " nodes, got ",
                            d.fields.size() - 1));
      Element e;
      e.type = type;
      e.line = d.line;
      for (int k = 0; k < it->second; ++k) e.nodes.push_back(node(b, d, 1 + k, msg("node ", k + 1)));
      if (elements_.count(eid))
        fail(b, d.line, msg("duplicate element number ", eid, " (also at line ", elements_[eid].line, ")"));
      elements_[eid] = e;
      if (!set.empty()) elsets_[set].push_back(eid);
    }
  }

  // *NSET / *ELSET data: numbers or names of sets defined before; GENERATE: first, last, increment.
  template <class Resolve>
  void set_data(const Block& b, bool generate, std::vector<long>& out, const std::map<std::string, std::vector<long>>& sets,
                Resolve exists) const {
    for (const DataLine& d : b.data) {
      if (generate) {
        no_more(b, d, 3);
        const long first = integer(b, d, 0, "first"), last = integer(b, d, 1, "last");
        const long inc = d.fields.size() > 2 && !d.fields[2].empty() ? integer(b, d, 2, "increment") : 1;
        if (inc <= 0 || last < first) fail(b, d.line, msg("GENERATE: expected first <= last and increment > 0, got ",
                                                         first, ", ", last, ", ", inc));
        for (long i = first; i <= last; i += inc) {
          if (!exists(i)) fail(b, d.line, msg("GENERATE: number ", i, " is not defined"));
          out.push_back(i);
        }
        continue;
      }
      for (size_t i = 0; i < d.fields.size(); ++i) {
        const std::string& s = d.fields[i];
        if (s.empty()) continue;
        if (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-') {
          const long id = integer(b, d, i, "number");
          if (!exists(id)) fail(b, d.line, msg("number ", id, " is not defined"));
          out.push_back(id);
        } else {
          auto it = sets.find(upper_case(s));
          if (it == sets.end()) fail(b, d.line, msg("set '", s, "' is not defined before this line"));
          out.insert(out.end(), it->second.begin(), it->second.end());
        }
      }
    }
  }

  std::map<std::string, std::vector<long>> nset_ids_;
  // *NSET (kind "NSET") or *ELSET: the named set gets the block's ids.
  template <class Exists>
  void id_set(const Block& b, const char* kind, std::map<std::string, std::vector<long>>& sets, Exists exists) {
    only(b, {kind, "GENERATE"});
    auto& ids = sets[upper_case(param(b, kind, true))];
    set_data(b, b.params.count("GENERATE") > 0, ids, sets, exists);
  }
  void finish_nsets() {
    for (const auto& [name, ids] : nset_ids_) {
      std::vector<int> n;
      for (long id : ids) n.push_back(index_.at(id));
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
      nsets_[name] = n;
    }
  }

  void materials() {
    const Block* current = nullptr;
    std::string name;
    std::set<std::string> given;
    auto close = [&] {
      if (!current) return;
      if (!given.count("*ELASTIC")) fail(*current, current->line, msg("material ", name, " has no *ELASTIC"));
      if (!given.count("*DENSITY")) fail(*current, current->line, msg("material ", name, " has no *DENSITY"));
    };
    for (const Block& b : blocks_) {
      if (b.key == "*MATERIAL") {
        close();
        only(b, {"NAME"});
        name = upper_case(param(b, "NAME", true));
        if (materials_.count(name))
          fail(b, b.line, msg("material ", name, " is defined twice (also at line ", material_lines_[name], ")"));
        current = &b;
        given.clear();
        materials_[name].name = name;
        material_lines_[name] = b.line;
        continue;
      }
      if (b.key != "*ELASTIC" && b.key != "*DENSITY") {
        close();
        current = nullptr;
        continue;
      }
      if (!current) fail(b, b.line, "expected it after a *MATERIAL");
      if (!given.insert(b.key).second) fail(b, b.line, msg("given twice for material ", name));
      if (b.data.size() != 1) fail(b, b.line, msg("expected one data line, got ", b.data.size()));
      const DataLine& d = b.data.front();
      Material& m = materials_[name];
      if (b.key == "*ELASTIC") {
        only(b, {"TYPE"});
        if (b.params.count("TYPE") && upper_case(b.params.at("TYPE")) != "ISOTROPIC")
          fail(b, b.line, msg("TYPE=", b.params.at("TYPE"), " is not supported; expected ISOTROPIC"));
        no_more(b, d, 2);
        m.E = number(b, d, 0, "E");
        m.nu = number(b, d, 1, "nu");
        if (!(m.E > 0)) fail(b, d.line, msg("expected E > 0, got ", m.E));
        if (!(m.nu > -1 && m.nu < 0.5)) fail(b, d.line, msg("expected -1 < nu < 0.5, got ", m.nu));
      } else {
        only(b, {});
        no_more(b, d, 1);
        m.rho = number(b, d, 0, "density");
        if (!(m.rho > 0)) fail(b, d.line, msg("expected a density > 0, got ", m.rho));
      }
    }
    close();
  }

  const Material& material(const Block& b) const {
    const std::string name = upper_case(param(b, "MATERIAL", true));
    auto it = materials_.find(name);
    if (it == materials_.end()) fail(b, b.line, msg("material ", name, " is not defined by a *MATERIAL"));
    return it->second;
  }

  // The elements of ELSET=, each of `type` (or one of `types`) and given one property.
  std::vector<long> members(const Block& b, std::initializer_list<const char*> types) {
    const std::string name = upper_case(param(b, "ELSET", true));
    auto it = elsets_.find(name);
    if (it == elsets_.end()) fail(b, b.line, msg("element set ", name, " is not defined"));
    std::vector<long> ids = it->second;
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (long id : ids) {
      Element& e = elements_.at(id);
      bool ok = false;
      std::string list;
      for (const char* t : types) {
        ok = ok || e.type == t;
        list += (list.empty() ? "" : " or ") + std::string(t);
      }
      if (!ok) fail(b, b.line, msg("element ", id, " of set ", name, " is a ", e.type, "; expected ", list));
      if (e.used) fail(b, b.line, msg("element ", id, " of set ", name, " already has its property"));
      e.used = true;
    }
    return ids;
  }

  void beam_section(const Block& b) {
    only(b, {"ELSET", "MATERIAL", "SECTION"});
    const Material& m = material(b);
    const std::string type = upper_case(param(b, "SECTION", true));
    if (b.data.empty() || b.data.size() > 2)
      fail(b, b.line, msg("expected the section's dimensions and optionally n1 (2 data lines), got ", b.data.size(),
                          " lines"));
    const DataLine& d = b.data.front();
    std::vector<double> dim;
    for (size_t i = 0; i < d.fields.size(); ++i) dim.push_back(number(b, d, i, msg("dimension ", i + 1)));
    ElementSet es{.name = upper_case(param(b, "ELSET", true)), .kind = SetKind::Beam, .material = m};
    try {
      es.beam = abaqus_library_section(type, dim, m.nu);
    } catch (const InputError& e) {
      fail(b, d.line, e.what());
    }
    es.beam.theory = BeamTheory::Timoshenko;  // B31
    es.beam.orientation = Vec3(0, 0, -1);     // Abaqus's default n1
    if (b.data.size() == 2) {
      const DataLine& n = b.data[1];
      no_more(b, n, 3);
      es.beam.orientation = Vec3(number(b, n, 0, "n1 x"), number(b, n, 1, "n1 y"), number(b, n, 2, "n1 z"));
      if (!(es.beam.orientation.norm() > 0)) fail(b, n.line, "n1 is zero; expected a direction");
    }
    const int set = static_cast<int>(model_.sets.size());
    model_.sets.push_back(es);
    for (long id : members(b, {"B31"}))
      model_.beams.push_back(BeamElement{set, {elements_[id].nodes[0], elements_[id].nodes[1]}, id});
  }

  void shell_section(const Block& b) {
    only(b, {"ELSET", "MATERIAL"});
    if (b.data.size() != 1) fail(b, b.line, msg("expected one data line (the thickness), got ", b.data.size()));
    const DataLine& d = b.data.front();
    no_more(b, d, 2);  // thickness, integration points (not used)
    const ElementSet es{.name = upper_case(param(b, "ELSET", true)), .kind = SetKind::Shell, .material = material(b),
                        .shell = {.thickness = number(b, d, 0, "thickness")}};
    if (!(es.shell.thickness > 0)) fail(b, d.line, msg("expected a thickness > 0, got ", es.shell.thickness));
    const int set = static_cast<int>(model_.sets.size());
    model_.sets.push_back(es);
    for (long id : members(b, {"S4", "S4R", "S3"})) {
      const Element& e = elements_[id];
      ShellElement se{.set = set, .num_nodes = static_cast<int>(e.nodes.size()), .tag = id};
      std::copy(e.nodes.begin(), e.nodes.end(), se.nodes.begin());
      model_.shells.push_back(se);
    }
  }

  void mass(const Block& b) {
    only(b, {"ELSET"});
    if (b.data.size() != 1) fail(b, b.line, msg("expected one data line (the mass), got ", b.data.size()));
    no_more(b, b.data[0], 1);
    const double m = number(b, b.data[0], 0, "mass");
    if (!(m > 0)) fail(b, b.data[0].line, msg("expected a mass > 0, got ", m));
    for (long id : members(b, {"MASS"})) {
      model_.masses.push_back(PointMass{.name = msg("MASS ", id), .node = elements_[id].nodes[0],
                                        .M = point_mass_matrix(m, Mat3::Zero(), Vec3::Zero())});
    }
  }

  void rotary_inertia(const Block& b) {
    only(b, {"ELSET"});
    if (b.data.size() != 1) fail(b, b.line, msg("expected one data line (I11, I22, I33, I12, I13, I23), got ",
                                                b.data.size()));
    const DataLine& d = b.data[0];
    no_more(b, d, 6);
    double v[6] = {0, 0, 0, 0, 0, 0};
    static const char* names[] = {"I11", "I22", "I33", "I12", "I13", "I23"};
    for (size_t i = 0; i < 6; ++i) v[i] = i < 3 || (i < d.fields.size() && !d.fields[i].empty()) ? number(b, d, i, names[i]) : 0;
    Mat3 I;
    I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
    try {
      core::require_physical_inertia(I, "rotary inertia", false);
    } catch (const InputError& e) {
      fail(b, d.line, e.what());
    }
    for (long id : members(b, {"ROTARYI"})) {
      PointMass pm{.name = msg("ROTARYI ", id), .node = elements_[id].nodes[0]};
      pm.M.bottomRightCorner<3, 3>() = I;
      model_.masses.push_back(pm);
    }
  }

  void rigid_body(const Block& b) {
    only(b, {"REFNODE", "TIENSET"});
    if (!b.data.empty()) fail(b, b.data[0].line, "expected no data lines");
    RigidLink link;
    const std::string ref = param(b, "REFNODE", true);
    const std::string set = upper_case(param(b, "TIENSET", true));
    if (long id = 0; parse_integer(ref, id)) {
      auto it = index_.find(id);
      if (it == index_.end()) fail(b, b.line, msg("REF NODE=", ref, ": node ", id, " is not defined by *NODE"));
      link.reference = it->second;
    } else {
      auto it = nsets_.find(upper_case(ref));
      if (it == nsets_.end() || it->second.size() != 1)
        fail(b, b.line, msg("REF NODE=", ref, ": expected a node number or a node set of one node"));
      link.reference = it->second.front();
    }
    auto it = nsets_.find(set);
    if (it == nsets_.end()) fail(b, b.line, msg("TIE NSET=", set, " is not defined by *NSET or *NODE, NSET="));
    link.dependents = it->second;
    if (std::binary_search(link.dependents.begin(), link.dependents.end(), link.reference))
      fail(b, b.line, msg("TIE NSET=", set, " holds the reference node ", model_.node_tags[link.reference]));
    link.name = msg("*RIGID BODY ", set);
    model_.rigid_links.push_back(link);
  }
};

}  // namespace

Model read_abaqus_deck(const std::string& path) { return AbaqusReader(path).read(); }

}  // namespace fmbd::fem
