#include "fem/assembly.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "fem/line_element.hpp"
#include "core/errors.hpp"
#include "fem/element_scatter.hpp"
#include "fem/huge_pages.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::fem {
namespace {

using detail::for_each_element;
using detail::scatter;
using detail::Triplets;

}  // namespace

int num_element_items(const Model& model) {
  return static_cast<int>(model.beams.size() + model.shells.size() + model.masses.size());
}

void visit_elements(const Model& model, MassFormulation form, int first, int last, const ElementVisitor& visit) {
  const int nb = static_cast<int>(model.beams.size()), ns = static_cast<int>(model.shells.size());
  first = std::max(first, 0);
  last = std::min(last, num_element_items(model));
  std::vector<std::array<Vec3, 9>> directors;
  if (last > nb && first < nb + ns) directors = shell_directors(model);
  for_each_element(
      model, first, last, "",
      [&](const BeamElement& e, const ElementSet& set, const Vec3& x1, const Vec3& x2) {
        const Eigen::MatrixXd Ke = line_element_stiffness(x1, x2, set);
        const Eigen::MatrixXd Me = line_element_mass(x1, x2, set, form);
        visit(e.nodes.data(), 2, &Ke, Me);
      },
      [&](int k, const ShellElement& e, const ElementSet& set, const std::vector<Vec3>& xs) {
        const ShellMatrices sm = shell_matrices(xs, set.material, set.shell.thickness, form, e.tag, &directors[k]);
        visit(e.nodes.data(), e.num_nodes, &sm.K, sm.M);
      });

  for (int k = std::max(first - nb - ns, 0); k < last - nb - ns; ++k) {
    const PointMass& pm = model.masses[k];
    FMBD_CHECK(pm.node >= 0 && pm.node < model.num_nodes(), "concentrated mass ", pm.name);
    visit(&pm.node, 1, nullptr, pm.M);
  }
}

namespace {

// The items' node lists (beams, shells, concentrated masses), in visit order.
std::vector<std::pair<const int*, int>> item_nodes(const Model& model) {
  std::vector<std::pair<const int*, int>> items;
  items.reserve(num_element_items(model));
  for (const BeamElement& e : model.beams) items.emplace_back(e.nodes.data(), 2);
  for (const ShellElement& e : model.shells) items.emplace_back(e.nodes.data(), e.num_nodes);
  for (const PointMass& pm : model.masses) items.emplace_back(&pm.node, 1);
  return items;
}

// Node graph in CSR form: the nodes sharing an item with node b, ascending, in
// nbr[ptr[b], ptr[b + 1]). Each link is a dense 6 x 6 block of the matrices.
struct NodeGraph {
  std::vector<int> ptr, nbr;
};

NodeGraph node_graph(const Model& model, const std::vector<std::pair<const int*, int>>& items) {
  const int nn = model.num_nodes();
  std::vector<int> iptr(nn + 1, 0), inc;  // items incident on each node
  for (const auto& [nodes, count] : items)
    for (int a = 0; a < count; ++a) {
      FMBD_CHECK(nodes[a] >= 0 && nodes[a] < nn, "element node index ", nodes[a], " of ", nn);
      ++iptr[nodes[a] + 1];
    }
  for (int b = 0; b < nn; ++b) iptr[b + 1] += iptr[b];
  inc.resize(iptr[nn]);
  std::vector<int> fill(iptr.begin(), iptr.end() - 1);
  for (int k = 0; k < static_cast<int>(items.size()); ++k)
    for (int a = 0; a < items[k].second; ++a) inc[fill[items[k].first[a]]++] = k;
  NodeGraph g;
  g.ptr.assign(nn + 1, 0);
  std::vector<int> mark(nn, -1);
  for (int b = 0; b < nn; ++b) {
    for (int p = iptr[b]; p < iptr[b + 1]; ++p) {
      const auto& [nodes, count] = items[inc[p]];
      for (int a = 0; a < count; ++a)
        if (mark[nodes[a]] != b) {
          mark[nodes[a]] = b;
          g.nbr.push_back(nodes[a]);
        }
    }
    std::sort(g.nbr.begin() + g.ptr[b], g.nbr.end());
    g.ptr[b + 1] = static_cast<int>(g.nbr.size());
  }
  return g;
}

// A matrix over the node graph's blocks, all values zero: column 6 b + j holds
// the rows 6 a + i of b's neighbours a in order, so an element's 6 x 6 block
// (a, b) is six runs of six consecutive values.
SparseMatrix block_matrix(const NodeGraph& g) {
  const int nn = static_cast<int>(g.ptr.size()) - 1;
  SparseMatrix A(kDofsPerNode * nn, kDofsPerNode * nn);
  const Eigen::Index nnz = Eigen::Index(kDofsPerNode) * kDofsPerNode * g.ptr[nn];
  A.resizeNonZeros(nnz);
  advise_huge_pages(A.valuePtr(), nnz * sizeof(double));
  advise_huge_pages(A.innerIndexPtr(), nnz * sizeof(int));
  int* outer = A.outerIndexPtr();
  int* inner = A.innerIndexPtr();
  for (int b = 0; b < nn; ++b) {
    const int deg = g.ptr[b + 1] - g.ptr[b];
    for (int j = 0; j < kDofsPerNode; ++j) {
      int p = outer[kDofsPerNode * b + j] = kDofsPerNode * (kDofsPerNode * g.ptr[b] + deg * j);
      for (int k = g.ptr[b]; k < g.ptr[b + 1]; ++k)
        for (int i = 0; i < kDofsPerNode; ++i) inner[p++] = kDofsPerNode * g.nbr[k] + i;
    }
  }
  outer[kDofsPerNode * nn] = static_cast<int>(nnz);
  std::fill_n(A.valuePtr(), nnz, 0.0);
  return A;
}

// Drops the entries no element gave a nonzero to (as the triplet assembly
// never stored them), in place; the storage is then cut to size.
void drop_untouched(SparseMatrix& A, const std::vector<unsigned char>& touched) {
  int* outer = A.outerIndexPtr();
  int* inner = A.innerIndexPtr();
  double* value = A.valuePtr();
  int w = 0;
  for (Eigen::Index c = 0; c < A.outerSize(); ++c) {
    const int begin = outer[c], end = outer[c + 1];
    outer[c] = w;
    for (int p = begin; p < end; ++p)
      if (touched[p]) {
        inner[w] = inner[p];
        value[w++] = value[p];
      }
  }
  outer[A.outerSize()] = w;
  A.resizeNonZeros(w);
  A.data().squeeze();
}

}  // namespace

SystemMatrices assemble(const Model& model, MassFormulation form) {
  // Straight into the compressed matrices over the node graph's 6 x 6 blocks:
  // no triplets (2916 per 9-node shell and matrix, then sorted), each entry
  // summed in element order as setFromTriplets would, so K and M are the same
  // to the bit; entries no element touched with a nonzero are then dropped.
  const std::vector<std::pair<const int*, int>> items = item_nodes(model);
  const NodeGraph g = node_graph(model, items);
  SystemMatrices out;
  out.K = block_matrix(g);
  out.M = out.K;
  std::vector<unsigned char> touched_k(out.K.nonZeros(), 0), touched_m(out.K.nonZeros(), 0);
  const int* ptr = g.ptr.data();
  const int* nbr = g.nbr.data();
  auto add = [&](SparseMatrix& A, std::vector<unsigned char>& touched, const Eigen::MatrixXd& Ae,
                 const int* nodes, int count) {
    double* value = A.valuePtr();
    for (int b = 0; b < count; ++b) {
      const int nb = nodes[b], deg = ptr[nb + 1] - ptr[nb];
      for (int a = 0; a < count; ++a) {
        const int k = static_cast<int>(std::lower_bound(nbr + ptr[nb], nbr + ptr[nb + 1], nodes[a]) - nbr);
        const int base = kDofsPerNode * kDofsPerNode * ptr[nb] + kDofsPerNode * (k - ptr[nb]);
        for (int j = 0; j < kDofsPerNode; ++j)
          for (int i = 0; i < kDofsPerNode; ++i) {
            const double v = Ae(kDofsPerNode * a + i, kDofsPerNode * b + j);
            if (v == 0.0) continue;
            const int p = base + kDofsPerNode * deg * j + i;
            value[p] += v;
            touched[p] = 1;
          }
      }
    }
  };
  visit_elements(model, form, 0, num_element_items(model),
                 [&](const int* nodes, int num_nodes, const Eigen::MatrixXd* Ke, const Eigen::MatrixXd& Me) {
                   if (Ke) add(out.K, touched_k, *Ke, nodes, num_nodes);
                   add(out.M, touched_m, Me, nodes, num_nodes);
                 });
  drop_untouched(out.K, touched_k);
  drop_untouched(out.M, touched_m);
  return out;
}

SparseMatrix congruence(const SparseMatrix& T, const SparseMatrix& A) {
  FMBD_CHECK(A.rows() == T.rows() && A.cols() == T.rows(), "congruence: A is ", A.rows(), "x", A.cols(),
             ", T has ", T.rows(), " rows");
  const int nr = static_cast<int>(T.cols());
  // Rows of T (full DOF -> reduced columns), for the left factor T^T.
  const Eigen::SparseMatrix<double, Eigen::RowMajor, int> Tr = T;
  std::vector<double> acc(nr, 0.0);
  std::vector<int> mark(nr, -1), pattern;
  std::vector<int> outer(nr + 1, 0), inner;
  std::vector<double> values;
  inner.reserve(A.nonZeros() + A.nonZeros() / 8);
  values.reserve(inner.capacity());
  for (int c = 0; c < nr; ++c) {
    pattern.clear();
    for (SparseMatrix::InnerIterator tj(T, c); tj; ++tj)      // column c of A T
      for (SparseMatrix::InnerIterator aij(A, tj.row()); aij; ++aij) {
        const double w = aij.value() * tj.value();
        for (decltype(Tr)::InnerIterator ti(Tr, aij.row()); ti; ++ti) {  // rows of T^T (A T)
          const int r = ti.col();
          if (mark[r] != c) {
            mark[r] = c;
            acc[r] = 0.0;
            pattern.push_back(r);
          }
          acc[r] += ti.value() * w;
        }
      }
    std::sort(pattern.begin(), pattern.end());
    for (int r : pattern) {
      inner.push_back(r);
      values.push_back(acc[r]);
    }
    outer[c + 1] = static_cast<int>(inner.size());
  }
  SparseMatrix out(nr, nr);
  out.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), out.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), out.innerIndexPtr());
  std::copy(values.begin(), values.end(), out.valuePtr());
  return out;
}

SparseMatrix assemble_point_masses(const Model& model, const std::vector<PointMass>& masses) {
  Triplets t;
  for (const auto& pm : masses) {
    FMBD_CHECK(pm.node >= 0 && pm.node < model.num_nodes(), "concentrated mass ", pm.name);
    scatter(t, pm.M, &pm.node, 1);
  }
  SparseMatrix M(model.num_dofs(), model.num_dofs());
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

}  // namespace fmbd::fem
