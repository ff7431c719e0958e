#include "modes/mbdyn_export.hpp"

#include <Eigen/Geometry>
#include <fstream>
#include <iomanip>

#include "core/errors.hpp"
#include "core/files.hpp"

namespace fmbd::modes {

namespace {

/// max |a - b| / max |b| (0 for b = 0).
double relative_difference(const MatrixXd& a, const MatrixXd& b) {
  const double s = b.cwiseAbs().maxCoeff();
  return s > 0 ? (a - b).cwiseAbs().maxCoeff() / s : 0.0;
}

/// How far MBDyn's node sums over group 11 (alpha = sum m phi, h = sum m rho x phi
/// + J theta, the modal mass sum m phi_j . phi_k + theta_j . J theta_k) are from the
/// modal file's alpha, h and modal mass: zero up to round-off for a lumped-mass set.
Eigen::Vector3d lumped_invariants_difference(const ModalData& d, const ModeViews& v, const NodalLumpedMass& l) {
  const int nn = v.mesh.num_nodes(), nm = d.num_modes();
  MatrixXd alpha = MatrixXd::Zero(nm, 3), h = MatrixXd::Zero(nm, 3), mass = MatrixXd::Zero(nm, nm);
  for (int n = 0; n < nn; ++n) {
    const double m = l.translational(n, 0);
    const Vec3 rho = (v.mesh.nodes.row(n) - v.mesh.origin.transpose()).transpose();
    const Vec3 J = l.rotary.row(n).transpose();
    for (int j = 0; j < nm; ++j) {
      const Vec3 u = v.shapes[j].row(n).head<3>().transpose(), th = v.shapes[j].row(n).tail<3>().transpose();
      alpha.row(j) += m * u.transpose();
      h.row(j) += (m * rho.cross(u) + J.cwiseProduct(th)).transpose();
      for (int k = 0; k < nm; ++k) {
        const Vec3 uk = v.shapes[k].row(n).head<3>().transpose(), tk = v.shapes[k].row(n).tail<3>().transpose();
        mass(j, k) += m * u.dot(uk) + th.dot(J.cwiseProduct(tk));
      }
    }
  }
  return {relative_difference(alpha, d.alpha), relative_difference(h, d.h), relative_difference(mass, d.modal_mass)};
}

}  // namespace

std::string mbdyn_fem_path(const std::string& modal_file, MbdynFlavour flavour) {
  std::string p = mode_views_path(modal_file);
  return p.substr(0, p.size() - std::string(".modes.hdf").size()) +
         (flavour == MbdynFlavour::Release ? ".fem" : ".invariants.fem");
}

void write_mbdyn_fem(const std::string& path, const ModalData& d, const ModeViews& v, MbdynFlavour flavour,
                     const NodalLumpedMass* lumped) {
  const int nn = v.mesh.num_nodes(), nm = d.num_modes();
  const bool release = flavour == MbdynFlavour::Release;
  FMBD_CHECK(v.num_modes() == nm);
  FMBD_CHECK(!release || (lumped && lumped->translational.rows() == nn && lumped->rotary.rows() == nn),
             "the Release flavour needs the nodal lumped mass of every node");
  auto finish = [&](std::ofstream& os, const std::string& tmp) {
    os.close();
    if (!os) throw InputError(msg("MBDyn FEM file ", path, ": cannot write ", tmp, " (disk full?)"));
  };
  core::write_atomically(path, "MBDyn FEM file", [&](const std::string& tmp) {
    std::ofstream os(tmp);
    if (!os) throw InputError(msg("MBDyn FEM file ", path, ": cannot create ", tmp));
    os << std::setprecision(17) << std::scientific;
    auto end_group = [&] { os << "**\n"; };
    auto matrix = [&](const MatrixXd& A) {
      for (int r = 0; r < A.rows(); ++r) {
        for (int c = 0; c < A.cols(); ++c) os << (c ? " " : "") << A(r, c);
        os << "\n";
      }
    };
    auto matrix_group = [&](const char* number_and_title, const MatrixXd& A) {
      os << "** RECORD GROUP " << number_and_title << "\n";
      matrix(A);
      end_group();
    };
    os << "** MBDyn modal element FEM file of body '" << d.body << "', mode set '" << d.mode_set << "' (units "
       << d.units << "), written by " << d.generator << "; origin: the inboard node q\n";
    if (release) {
      const Eigen::Vector3d diff = lumped_invariants_difference(d, v, *lumped);
      os << std::setprecision(3) << "** for MBDyn 1.7.3 (record groups 1-13); group 11 is the lumped mass of the same mesh, "
         << "without its products of inertia\n** (largest " << lumped->dropped_products
         << " of the largest rotary term) and translation-rotation coupling (" << lumped->dropped_coupling
         << "); MBDyn's invariants 3 and 4 and modal mass\n** from it differ from the modal file's alpha, h and "
         << "modal mass by " << diff(0) << ", " << diff(1) << ", " << diff(2) << " (relative)\n"
         << std::setprecision(17);
    }
    else
      os << "** for MBDyn's development sources (record groups 14-18: the modal file's invariants; no group 11)\n";
    os << "** RECORD GROUP 1, HEADER\n**   REVISION, NODES, NORMAL, ATTACHMENT, CONSTRAINT, REJECTED MODES\n"
       << "REV0 " << nn << " " << nm << " 0 0 0\n";
    end_group();
    os << "** RECORD GROUP 2, FINITE ELEMENT NODE LIST\n";
    for (int n = 0; n < nn; ++n) os << v.mesh.node_tags[n] << (n + 1 < nn ? " " : "\n");
    end_group();
    matrix_group("3, INITIAL MODAL DISPLACEMENTS", MatrixXd::Zero(1, nm));
    matrix_group("4, INITIAL MODAL VELOCITIES", MatrixXd::Zero(1, nm));
    for (int a = 0; a < 3; ++a) {
      os << "** RECORD GROUP " << 5 + a << ", NODAL " << "XYZ"[a] << " COORDINATES\n";
      for (int n = 0; n < nn; ++n) os << v.mesh.nodes(n, a) - v.mesh.origin(a) << "\n";
      end_group();
    }
    os << "** RECORD GROUP 8, MODE SHAPES\n";
    for (int i = 0; i < nm; ++i) {
      os << "**    NORMAL MODE SHAPE #  " << i + 1 << " (" << d.frequency_hz(i) << " Hz)\n";
      matrix(v.shapes[i]);
    }
    end_group();
    matrix_group("9, MODAL MASS MATRIX", d.modal_mass);
    matrix_group("10, MODAL STIFFNESS MATRIX", d.modal_stiffness);
    if (release) {
      os << "** RECORD GROUP 11, DIAGONAL OF LUMPED MASS MATRIX\n";
      for (int n = 0; n < nn; ++n) {
        for (int a = 0; a < 3; ++a) os << (a ? " " : "") << lumped->translational(n, a);
        for (int a = 0; a < 3; ++a) os << " " << lumped->rotary(n, a);
        os << "\n";
      }
      end_group();
    }
    const Mat3 I_c = d.I_q - d.mass * (d.r_qc.squaredNorm() * Mat3::Identity() - d.r_qc * d.r_qc.transpose());
    os << "** RECORD GROUP 12, RIGID BODY INERTIA MATRIX\n" << d.mass << "\n";
    matrix(d.r_qc.transpose());
    matrix(I_c);
    end_group();
    matrix_group("13, MODAL DAMPING MATRIX", d.modal_damping);
    if (release) {
      os << "** END OF FILE\n";
      return finish(os, tmp);
    }
    matrix_group("14, INVARIANT 3", d.alpha.transpose());
    matrix_group("15, INVARIANT 4", d.h.transpose());
    // Groups 16-18 (mbdyn_export.hpp): three rows, the columns of MBDyn's 3 x 3NM
    // and 3 x NM^2 blocks in its order (mode j slow, mode k fast).
    FMBD_CHECK(static_cast<int>(d.M.size()) == nm && static_cast<int>(d.Y.size()) == nm &&
               static_cast<int>(d.P.size()) == nm, "modal data without first- and second-order integrals");
    os << "** RECORD GROUP 16, INVARIANT 8\n";
    for (int r = 0; r < 3; ++r) {
      for (int j = 0; j < nm; ++j)
        for (int c = 0; c < 3; ++c) os << (j + c ? " " : "") << d.M[j](c, r);  // Inv8_j = M_j^T
      os << "\n";
    }
    end_group();
    os << "** RECORD GROUP 17, INVARIANT 5\n";
    for (int r = 0; r < 3; ++r) {
      for (int j = 0; j < nm; ++j)
        for (int k = 0; k < nm; ++k) os << (j + k ? " " : "") << d.Y[j][k](r);  // Inv5_jk = Y_jk
      os << "\n";
    }
    end_group();
    os << "** RECORD GROUP 18, INVARIANT 9\n";
    for (int r = 0; r < 3; ++r) {
      for (int j = 0; j < nm; ++j)
        for (int k = 0; k < nm; ++k)
          for (int c = 0; c < 3; ++c) os << (j + k + c ? " " : "") << -d.P[k][j](r, c);  // Inv9_jk = -P_kj
      os << "\n";
    }
    end_group();
    os << "** END OF FILE\n";
    finish(os, tmp);
  });
}

}  // namespace fmbd::modes
