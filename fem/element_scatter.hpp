#pragma once
// The scatter of dense element matrices into global triplets (6 DOFs per
// node), used by the assembly of K_G (geometric_stiffness.cpp) and of point
// masses (assembly.cpp; K and M go straight into 6 x 6 blocks there, and the
// tests compare that with this route), and the element-naming prefix of their
// messages.
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "core/errors.hpp"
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

}  // namespace fmbd::fem::detail
