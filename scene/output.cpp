// Signal expansion and sampling; HDF5 (through core/hdf5_io) and CSV writers.
#include "scene/output.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/hdf5_io.hpp"
#include "core/so3.hpp"
#include "multibody/energy.hpp"
#include "multibody/kinematics.hpp"

namespace fmbd::multibody {

const std::vector<double>& TimeHistory::values_of(const std::string& name, int& width) const {
  for (size_t k = 0; k < signals.size(); ++k)
    if (signals[k].name == name) {
      width = signals[k].width();
      return values[k];
    }
  throw InputError(msg("the run has no output signal '", name, "'; the scene must sample it"));
}

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::vector<std::string> xyz(const std::string& prefix = "") { return {prefix + "x", prefix + "y", prefix + "z"}; }
const std::vector<std::string> kQuaternionColumns = {"w", "x", "y", "z"};

Eigen::Vector4d quaternion_of(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;  // one hemisphere, so that the history has no sign jumps at rest
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

}  // namespace

Sampler::Sampler(const System& sys, const OutputSpec& spec) : sys_(sys), ws_(sys) {
  auto add = [&](const std::string& name, std::vector<std::string> cols, const std::string& unit) {
    history_.signals.push_back({name, std::move(cols), unit});
    history_.values.emplace_back();
  };
  for (const SignalSpec& s : spec.signals) {
    Item it;
    it.kind = s.kind;
    it.euler = s.euler;
    if (!s.body.empty()) {
      it.index = sys.body_index(s.body);
      if (it.index < 0) throw InputError(msg("output: body '", s.body, "' is not a body of the system"));
    }
    switch (s.kind) {
      case SignalSpec::Kind::Joint: {
        it.index = sys.joint_index(s.joint);
        if (it.index < 0) throw InputError(msg("output: joint '", s.joint, "' is not a joint of the system"));
        const JointModel& j = sys.joints[it.index];
        std::vector<std::string> qc, uc;
        const int nt = static_cast<int>(j.translation_axes.size());
        if (j.type == JointType::Axes) {
          for (int k = 0; k < j.nq; ++k) qc.push_back(k < nt ? msg("t", k + 1) : msg("r", k - nt + 1));
          uc = qc;
        } else if (j.type == JointType::Spherical) {
          qc = kQuaternionColumns;
          uc = xyz("w");
        } else if (j.type == JointType::Free) {
          qc = {"x", "y", "z", "qw", "qx", "qy", "qz"};
          uc = {"vx", "vy", "vz", "wx", "wy", "wz"};
        }
        add(j.name + ".q", qc, "length, rad or quaternion");
        add(j.name + ".u", uc, "length/time or rad/time");
        break;
      }
      case SignalSpec::Kind::Body:
        add(s.body + ".position", xyz(), "length, W");
        add(s.body + ".quaternion", kQuaternionColumns, "R_WB");
        add(s.body + ".euler" + s.euler, {"a1", "a2", "a3"}, "deg, sequence " + s.euler);
        break;
      case SignalSpec::Kind::Node: {
        it.iface = sys.bodies[it.index].interface_index(s.interface);
        if (it.iface < 0) throw InputError(msg("output: body '", s.body, "' has no interface '", s.interface, "'"));
        const std::string n = s.body + "." + s.interface;
        add(n + ".position", xyz(), "length, W (deformed)");
        add(n + ".quaternion", kQuaternionColumns, "R_WN (deformed)");
        add(n + ".euler" + s.euler, {"a1", "a2", "a3"}, "deg, sequence " + s.euler);
        add(n + ".deflection", xyz(), "length, body axes (elastic)");
        add(n + ".rotation", xyz(), "rad, body axes (elastic small rotation)");
        break;
      }
      case SignalSpec::Kind::Modal: {
        std::vector<std::string> c;
        for (int k = 0; k < sys.bodies[it.index].nm; ++k) c.push_back(msg("eta_", k + 1));
        add(s.body + ".eta", c, "modal coordinate");
        for (auto& x : c) x += "_dot";
        add(s.body + ".eta_dot", c, "modal coordinate/time");
        break;
      }
      case SignalSpec::Kind::Energy:
        add("energy", {"kinetic", "strain", "gravity", "total"}, "energy");
        break;
      case SignalSpec::Kind::Momentum:
        add("momentum.linear", xyz(), "momentum, W");
        add("momentum.angular", xyz(), "angular momentum about W's origin, W");
        break;
    }
    items_.push_back(it);
  }
}

void Sampler::sample(const State& x) {
  update_kinematics(sys_, ws_, x.t, x.q, x.u, false);
  history_.time.push_back(x.t);
  size_t s = 0;
  auto put = [&](const auto& v) {
    auto& out = history_.values[s++];
    for (int k = 0; k < v.size(); ++k) out.push_back(v(k));
  };
  for (const Item& it : items_) {
    switch (it.kind) {
      case SignalSpec::Kind::Joint:
        put(joint_q(sys_, x.q, it.index));
        put(joint_u(sys_, x.u, it.index));
        break;
      case SignalSpec::Kind::Body: {
        const BodyFrame& f = ws_.frames[it.index];
        put(f.p_WB);
        put(quaternion_of(f.R_WB));
        put(Vec3(core::rotation_to_euler(it.euler, f.R_WB) * kRadToDeg));
        break;
      }
      case SignalSpec::Kind::Node: {
        const NodeFrame n = interface_frame(sys_, ws_, x.q, x.u, it.index, it.iface);
        put(n.p_WN);
        put(quaternion_of(n.R_WN));
        put(Vec3(core::rotation_to_euler(it.euler, n.R_WN) * kRadToDeg));
        put(n.deflection_B);
        put(n.rotation_B);
        break;
      }
      case SignalSpec::Kind::Modal:
        put(eta(sys_, x.q, it.index));
        put(eta_dot(sys_, x.u, it.index));
        break;
      case SignalSpec::Kind::Energy: {
        const Energy e = energy(sys_, ws_, x.t, x.q, x.u);
        put(Eigen::Vector4d(e.kinetic, e.strain, e.gravity, e.total()));
        break;
      }
      case SignalSpec::Kind::Momentum: {
        const Momentum m = momentum(sys_, ws_, x.t, x.q, x.u);
        put(m.linear_W);
        put(m.angular_W);
        break;
      }
    }
  }
}

std::vector<double> sample_times(double t0, double t_end, double dt) {
  std::vector<double> t;
  FMBD_CHECK(dt > 0);
  for (long k = 0;; ++k) {
    const double tk = t0 + k * dt;
    if (tk >= t_end - 1e-12 * std::max(1.0, std::abs(t_end))) break;
    t.push_back(tk);
  }
  return t;
}

void write_history_hdf5(const std::string& path, const TimeHistory& h, const std::string& units, bool complete,
                        const std::string& stop_reason, const std::map<std::string, std::string>& attributes) {
  namespace h5 = modes::h5;
  core::write_atomically(path, "output", [&](const std::string& tmp) {
    try {
      h5::Group f = h5::create_file(tmp);
      f.write_string_attribute("format", "fmbd-run");
      f.write_string_attribute("units", units);
      f.write_long_attribute("complete", complete ? 1 : 0);
      f.write_string_attribute("stop_reason", stop_reason);
      for (const auto& [k, v] : attributes)
        if (k != "format" && k != "units" && k != "complete" && k != "stop_reason") f.write_string_attribute(k, v);
      const hsize_t nt = h.time.size();
      f.write_doubles("time", h.time, {nt});
      h5::Group g = f.create_group("signals", true);
      for (size_t s = 0; s < h.signals.size(); ++s) {
        const Signal& sig = h.signals[s];
        g.write_doubles(sig.name, h.values[s], {nt, static_cast<hsize_t>(sig.width())});
        const h5::Group ds = g.open_object(sig.name);
        std::string cols;
        for (const auto& c : sig.columns) cols += (cols.empty() ? "" : ",") + c;
        ds.write_string_attribute("columns", cols);
        ds.write_string_attribute("unit", sig.unit);
      }
      g.close();
      f.close();
    } catch (const InputError& e) {
      throw InputError(msg("output ", path, ": cannot be written (", e.what(), ")"));
    }
  });
}

void write_history_csv(const std::string& path, const TimeHistory& h, bool complete) {
  core::write_atomically(path, "output", [&](const std::string& tmp) {
    std::ofstream f(tmp);
    if (!f) throw InputError(msg("output ", path, ": cannot be written (folder missing or not writable)"));
    f.precision(17);
    f << "# complete = " << (complete ? "true" : "false") << "\n";
    f << "time";
    for (const Signal& s : h.signals)
      for (const auto& c : s.columns) f << "," << s.name << "[" << c << "]";
    f << "\n";
    for (int r = 0; r < h.samples(); ++r) {
      f << h.time[r];
      for (size_t s = 0; s < h.signals.size(); ++s) {
        const int k = h.signals[s].width();
        for (int c = 0; c < k; ++c) f << "," << h.values[s][static_cast<size_t>(r) * k + c];
      }
      f << "\n";
    }
    f.flush();
    if (!f) throw InputError(msg("output ", path, ": write failed"));
  });
}

HistoryFileInfo read_history_info(const std::string& path) {
  namespace h5 = modes::h5;
  h5::Group f = h5::open_file(path);
  HistoryFileInfo info;
  info.complete = f.read_long_attribute("complete") != 0;
  for (const auto& a : f.attribute_names())
    if (f.attribute_is_string(a)) info.attributes[a] = f.read_string_attribute(a);
  const auto ts = f.dataset_shape("time");
  info.samples = ts.empty() ? 0 : static_cast<int>(ts[0]);
  h5::Group g = f.open_group("signals");
  for (const auto& n : g.child_names()) {
    info.signals.push_back(n);
    const auto s = g.dataset_shape(n);
    info.shapes[n] = std::vector<unsigned long long>(s.begin(), s.end());
  }
  return info;
}

std::vector<double> read_history_signal(const std::string& path, const std::string& signal) {
  namespace h5 = modes::h5;
  h5::Group f = h5::open_file(path);
  h5::Shape shape;
  if (signal == "time") return f.read_doubles_any("time", shape);
  return f.open_group("signals").read_doubles_any(signal, shape);
}

}  // namespace fmbd::multibody
