#pragma once
// The scatter of dense element matrices into global triplets (6 DOFs per
// node), used by the assembly of K_G (geometric_stiffness.cpp) and of point
// masses (assembly.cpp; K and M go straight into 6 x 6 blocks there, and the
// tests compare that with this route); the element-naming prefix of their
// messages; and the one loop over the beams and shells that both run.
#include <Eigen/SparseCore>
#include <algorithm>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "fem/line_element.hpp"
#include "fem/model.hpp"

namespace fmbd::fem::detail {

using Triplets = std::vector<Eigen::Triplet<double, int>>;

/// Scatters a dense element matrix over the 6-DOF blocks of its nodes.
template <class Mat>
void scatter(Triplets& out, const Mat& Ke, const int* nodes, int num_nodes) {
  for (int a = 0; a < num_nodes; ++a)
    for (int b = 0; b < num_nodes; ++b)
      for (int i = 0; i < kDofsPerNode; ++i)
        for (int j = 0; j < kDofsPerNode; ++j) {
          const double v = Ke(kDofsPerNode * a + i, kDofsPerNode * b + j);
          if (v != 0.0) out.emplace_back(kDofsPerNode * nodes[a] + i, kDofsPerNode * nodes[b] + j, v);
        }
}

/// "MODEL: KIND element TAG in set 'NAME': ", what precedes an element's error.
inline std::string element_where(const Model& model, const std::string& kind, long tag, int set) {
  return msg(model.source.empty() ? "model" : model.source, ": ", kind, " element ", tag, " in set '",
             set >= 0 && set < static_cast<int>(model.sets.size()) ? model.sets[set].name : "?", "': ");
}

/// Runs beam(e, set, x1, x2) on the beams and shell(k, e, set, xs) on the
/// shells (k its index in model.shells, xs its nodes' positions) among items
/// [first, last) of fem::visit_elements' numbering; an InputError either
/// throws gets the element_where prefix, its kind after `what` ("" or e.g.
/// "geometric stiffness of ").
template <class Beam, class Shell>
void for_each_element(const Model& model, int first, int last, const std::string& what, Beam&& beam, Shell&& shell) {
  const int nb = static_cast<int>(model.beams.size()), ns = static_cast<int>(model.shells.size());
  for (int k = std::max(first, 0); k < std::min(last, nb); ++k) {
    const BeamElement& e = model.beams[k];
    FMBD_CHECK(e.set >= 0 && e.set < static_cast<int>(model.sets.size()));
    const ElementSet& set = model.sets[e.set];
    try {
      beam(e, set, model.nodes[e.nodes[0]], model.nodes[e.nodes[1]]);
    } catch (const InputError& err) {
      throw InputError(element_where(model, what + line_element_kind(set), e.tag, e.set) + err.what());
    }
  }
  std::vector<Vec3> xs;
  for (int k = std::max(first - nb, 0); k < std::min(last - nb, ns); ++k) {
    const ShellElement& e = model.shells[k];
    FMBD_CHECK(e.set >= 0 && e.set < static_cast<int>(model.sets.size()));
    const ElementSet& set = model.sets[e.set];
    if (set.kind != SetKind::Shell)
      throw InputError(element_where(model, what + "shell", e.tag, e.set) + "its set is not a shell set");
    xs.clear();
    for (int a = 0; a < e.num_nodes; ++a) xs.push_back(model.nodes[e.nodes[a]]);
    try {
      shell(k, e, set, xs);
    } catch (const InputError& err) {
      throw InputError(element_where(model, what + "shell", e.tag, e.set) + err.what());
    }
  }
}

}  // namespace fmbd::fem::detail
