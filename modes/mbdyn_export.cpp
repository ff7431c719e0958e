#include "modes/mbdyn_export.hpp"

#include <fstream>
#include <iomanip>

#include "core/errors.hpp"
#include "core/files.hpp"

namespace fmbd::modes {

std::string mbdyn_fem_path(const std::string& modal_file) {
  std::string p = mode_views_path(modal_file);
  return p.substr(0, p.size() - std::string(".modes.hdf").size()) + ".fem";
}

void write_mbdyn_fem(const std::string& path, const ModalData& d, const ModeViews& v) {
  const int nn = v.mesh.num_nodes(), nm = d.num_modes();
  FMBD_CHECK(v.num_modes() == nm);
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
    os << "** MBDyn modal element FEM file of body '" << d.body << "', mode set '" << d.mode_set << "' (units "
       << d.units << "), written by " << d.generator << "; origin: the inboard node q\n";
    os << "** RECORD GROUP 1, HEADER\n**   REVISION, NODES, NORMAL, ATTACHMENT, CONSTRAINT, REJECTED MODES\n"
       << "REV0 " << nn << " " << nm << " 0 0 0\n";
    end_group();
    os << "** RECORD GROUP 2, FINITE ELEMENT NODE LIST\n";
    for (int n = 0; n < nn; ++n) os << v.mesh.node_tags[n] << (n + 1 < nn ? " " : "\n");
    end_group();
    os << "** RECORD GROUP 3, INITIAL MODAL DISPLACEMENTS\n";
    matrix(MatrixXd::Zero(1, nm));
    end_group();
    os << "** RECORD GROUP 4, INITIAL MODAL VELOCITIES\n";
    matrix(MatrixXd::Zero(1, nm));
    end_group();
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
    os << "** RECORD GROUP 9, MODAL MASS MATRIX\n";
    matrix(d.modal_mass);
    end_group();
    os << "** RECORD GROUP 10, MODAL STIFFNESS MATRIX\n";
    matrix(d.modal_stiffness);
    end_group();
    const Mat3 I_c = d.I_q - d.mass * (d.r_qc.squaredNorm() * Mat3::Identity() - d.r_qc * d.r_qc.transpose());
    os << "** RECORD GROUP 12, RIGID BODY INERTIA MATRIX\n" << d.mass << "\n";
    matrix(d.r_qc.transpose());
    matrix(I_c);
    end_group();
    os << "** RECORD GROUP 13, MODAL DAMPING MATRIX\n";
    matrix(d.modal_damping);
    end_group();
    os << "** RECORD GROUP 14, INVARIANT 3\n";
    matrix(d.alpha.transpose());
    end_group();
    os << "** RECORD GROUP 15, INVARIANT 4\n";
    matrix(d.h.transpose());
    end_group();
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
    os.close();
    if (!os) throw InputError(msg("MBDyn FEM file ", path, ": cannot write ", tmp, " (disk full?)"));
  });
}

}  // namespace fmbd::modes
