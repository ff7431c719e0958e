// SUNDIALS drivers (CVODE BDF + dense Newton, ARKODE ERK adaptive/fixed,
// ARKODE DIRK at a fixed step) over x = (q, u).
#include "multibody/integrate.hpp"

#include <arkode/arkode_arkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/generalized_alpha.hpp"
#include "multibody/linearize.hpp"
#include "multibody/rhs_jacobian.hpp"

namespace fmbd::multibody {
namespace {

struct Context {
  const System& sys;
  Workspace ws;
  VectorXd x, xd, inc;
  MatrixXd J;
  void* mem = nullptr;       // for the error weights and step of the Jacobian's increments
  bool cvode = false;
  long jacobian_evaluations_of_f = 0;  // F evaluations inside the modal Jacobian
  std::string error;
  explicit Context(const System& s) : sys(s), ws(s) {}
};

int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* c = static_cast<Context*>(user);
  const int n = c->sys.nq() + c->sys.nv();
  c->x = Eigen::Map<const VectorXd>(N_VGetArrayPointer(y), n);
  try {
    state_derivative(c->sys, c->ws, t, c->x, c->xd);
  } catch (const std::exception& e) {
    c->error = e.what();
    return -1;  // unrecoverable: stop the run
  }
  Eigen::Map<VectorXd>(N_VGetArrayPointer(ydot), n) = c->xd;
  return 0;
}

// The modal Jacobian (rhs_jacobian.hpp) with the joint columns' increments
// chosen as SUNDIALS' own dense difference quotient chooses them
// (cvLsDenseDQJac: sqrt(uround) |y_j|, at least 1000 uround |h| n |fy|_wrms / w_j),
// so that those columns are the ones the difference-quotient option would form.
int jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix A, void* user, N_Vector tmp1, N_Vector, N_Vector) {
  auto* c = static_cast<Context*>(user);
  const int n = c->sys.nq() + c->sys.nv();
  realtype h = 0;
  const int f1 = c->cvode ? CVodeGetErrWeights(c->mem, tmp1) : ARKStepGetErrWeights(c->mem, tmp1);
  const int f2 = c->cvode ? CVodeGetCurrentStep(c->mem, &h) : ARKStepGetCurrentStep(c->mem, &h);
  if (f1 < 0 || f2 < 0) {
    c->error = msg("SUNDIALS error weights or step unavailable (flags ", f1, ", ", f2, ")");
    return -1;
  }
  const double eps = std::numeric_limits<double>::epsilon();
  const double fnorm = N_VWrmsNorm(fy, tmp1);
  const double min_inc = fnorm != 0 ? 1000 * std::abs(h) * eps * n * fnorm : 1.0;
  const Eigen::Map<const VectorXd> Y(N_VGetArrayPointer(y), n), W(N_VGetArrayPointer(tmp1), n);
  c->x = Y;
  c->inc.resize(n);
  for (int k = 0; k < n; ++k) c->inc(k) = std::max(std::sqrt(eps) * std::abs(Y(k)), min_inc / W(k));
  try {
    c->jacobian_evaluations_of_f +=
        modal_jacobian(c->sys, c->ws, t, c->x, Eigen::Map<const VectorXd>(N_VGetArrayPointer(fy), n), c->inc, c->J);
  } catch (const std::exception& e) {
    c->error = e.what();
    return -1;
  }
  Eigen::Map<MatrixXd>(SUNDenseMatrix_Data(A), n, n) = c->J;
  return 0;
}

State to_state(const System& sys, double t, N_Vector y) {
  const double* Y = N_VGetArrayPointer(y);
  State s{t, Eigen::Map<const VectorXd>(Y, sys.nq()), Eigen::Map<const VectorXd>(Y + sys.nq(), sys.nv())};
  normalize_quaternions(sys, s.q);
  apply_prescribed(sys, t, s.q, s.u);
  return s;
}

struct Sundials {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  bool cvode = false;
  ~Sundials() {
    if (mem) {
      if (cvode) CVodeFree(&mem); else ARKStepFree(&mem);
    }
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

void check_flag(int flag, const char* what) {
  if (flag < 0) throw InternalError(msg("SUNDIALS ", what, " failed with flag ", flag));
}

}  // namespace

const char* method_name(Method m) {
  switch (m) {
    case Method::CvodeBdf: return "cvode-bdf";
    case Method::ArkodeErk: return "arkode-erk";
    case Method::FixedErk: return "fixed-erk";
    case Method::FixedDirk: return "fixed-dirk";
    case Method::GeneralizedAlpha: return "generalized-alpha";
  }
  return "?";
}

Method method_from_name(const std::string& n) {
  for (Method m : {Method::CvodeBdf, Method::ArkodeErk, Method::FixedErk, Method::FixedDirk, Method::GeneralizedAlpha})
    if (n == method_name(m)) return m;
  throw InputError(msg("integrator: expected one of cvode-bdf, arkode-erk, fixed-erk, fixed-dirk, generalized-alpha, ",
                       "found '", n, "'"));
}

const char* jacobian_name(Jacobian j) {
  return j == Jacobian::Modal ? "modal" : "difference-quotient";
}

Jacobian jacobian_from_name(const std::string& n) {
  for (Jacobian j : {Jacobian::Modal, Jacobian::DifferenceQuotient})
    if (n == jacobian_name(j)) return j;
  throw InputError(msg("integrator: jacobian: expected modal or difference-quotient, found '", n, "'"));
}

RunResult integrate(const System& sys, const State& x0, double t_end, const IntegratorOptions& opt,
                    const std::vector<double>& sample_times, const SampleCallback& on_sample) {
  const bool galpha = opt.method == Method::GeneralizedAlpha;
  const bool fixed = opt.method == Method::FixedErk || opt.method == Method::FixedDirk || galpha;
  if (fixed && !(opt.step > 0)) throw InputError(msg("integrator ", method_name(opt.method), ": expected step > 0"));
  if ((!fixed || galpha) && !(opt.rtol > 0 && opt.atol > 0))
    throw InputError(msg("integrator ", method_name(opt.method), ": expected rtol > 0 and atol > 0, found ", opt.rtol,
                         ", ", opt.atol));
  if (!(t_end >= x0.t)) throw InputError(msg("integrator: t_end ", t_end, " before t0 ", x0.t));
  if (x0.q.size() != sys.nq() || x0.u.size() != sys.nv())
    throw InputError(msg("integrator: state sizes (", x0.q.size(), ", ", x0.u.size(), "), expected (", sys.nq(), ", ",
                         sys.nv(), ")"));
  if (galpha) {
    generalized_alpha_parameters(opt.rho_inf);  // checks rho_inf before any work
    return integrate_generalized_alpha(sys, x0, t_end, opt, sample_times, on_sample);
  }
  Context c(sys);
  Sundials S;
  const int n = sys.nq() + sys.nv();
  check_flag(SUNContext_Create(nullptr, &S.ctx), "SUNContext_Create");
  S.y = N_VNew_Serial(n, S.ctx);
  Eigen::Map<VectorXd>(N_VGetArrayPointer(S.y), n) << x0.q, x0.u;
  RunResult res;
  res.final_state = x0;
  IntegratorStats& st = res.stats;
  // Highest linearised frequency, for the explicit methods' stiffness diagnostic.
  if (opt.method == Method::ArkodeErk || opt.method == Method::FixedErk) {
    try {
      const Linearization lin = linearize(sys, x0);
      st.omega_max = lin.omega2.size() ? std::sqrt(std::max(0.0, lin.omega2.maxCoeff())) : 0.0;
    } catch (const std::exception&) {
      st.omega_max = 0;
    }
  }
  if (opt.method == Method::CvodeBdf) {
    S.cvode = true;
    S.mem = CVodeCreate(CV_BDF, S.ctx);
    check_flag(CVodeInit(S.mem, rhs, x0.t, S.y), "CVodeInit");
    check_flag(CVodeSetUserData(S.mem, &c), "CVodeSetUserData");
    c.mem = S.mem;
    c.cvode = true;
    S.A = SUNDenseMatrix(n, n, S.ctx);
    S.LS = SUNLinSol_Dense(S.y, S.A, S.ctx);
    check_flag(CVodeSetLinearSolver(S.mem, S.LS, S.A), "CVodeSetLinearSolver");  // difference quotient unless:
    if (opt.jacobian == Jacobian::Modal) check_flag(CVodeSetJacFn(S.mem, jacobian), "CVodeSetJacFn");
    check_flag(CVodeSetMaxNumSteps(S.mem, opt.max_steps), "CVodeSetMaxNumSteps");
    check_flag(CVodeSetStopTime(S.mem, t_end), "CVodeSetStopTime");
    check_flag(CVodeSStolerances(S.mem, opt.rtol, opt.atol), "CVodeSStolerances");
    if (opt.order > 0) check_flag(CVodeSetMaxOrd(S.mem, opt.order), "CVodeSetMaxOrd");
    if (opt.step > 0) check_flag(CVodeSetInitStep(S.mem, opt.step), "CVodeSetInitStep");
    if (opt.max_step > 0) check_flag(CVodeSetMaxStep(S.mem, opt.max_step), "CVodeSetMaxStep");
  } else {
    const bool implicit = opt.method == Method::FixedDirk;
    S.mem = implicit ? ARKStepCreate(nullptr, rhs, x0.t, S.y, S.ctx) : ARKStepCreate(rhs, nullptr, x0.t, S.y, S.ctx);
    if (!S.mem) throw InternalError("ARKStepCreate failed");
    check_flag(ARKStepSetUserData(S.mem, &c), "ARKStepSetUserData");
    c.mem = S.mem;
    check_flag(ARKStepSetMaxNumSteps(S.mem, opt.max_steps), "ARKStepSetMaxNumSteps");
    check_flag(ARKStepSetStopTime(S.mem, t_end), "ARKStepSetStopTime");
    if (opt.order > 0) check_flag(ARKStepSetOrder(S.mem, opt.order), "ARKStepSetOrder");
    if (implicit) {
      // Fixed step: no error test; the tolerances only stop the Newton iteration, kept tight.
      S.A = SUNDenseMatrix(n, n, S.ctx);
      S.LS = SUNLinSol_Dense(S.y, S.A, S.ctx);
      check_flag(ARKStepSetLinearSolver(S.mem, S.LS, S.A), "ARKStepSetLinearSolver");
      if (opt.jacobian == Jacobian::Modal) check_flag(ARKStepSetJacFn(S.mem, jacobian), "ARKStepSetJacFn");
      check_flag(ARKStepSStolerances(S.mem, 1e-10, 1e-12), "ARKStepSStolerances");
      check_flag(ARKStepSetMaxNonlinIters(S.mem, 10), "ARKStepSetMaxNonlinIters");
      check_flag(ARKStepSetFixedStep(S.mem, opt.step), "ARKStepSetFixedStep");
    } else if (opt.method == Method::FixedErk) {
      check_flag(ARKStepSStolerances(S.mem, 1.0, 1.0), "ARKStepSStolerances");
      check_flag(ARKStepSetFixedStep(S.mem, opt.step), "ARKStepSetFixedStep");
    } else {
      check_flag(ARKStepSStolerances(S.mem, opt.rtol, opt.atol), "ARKStepSStolerances");
      if (opt.step > 0) check_flag(ARKStepSetInitStep(S.mem, opt.step), "ARKStepSetInitStep");
      if (opt.max_step > 0) check_flag(ARKStepSetMaxStep(S.mem, opt.max_step), "ARKStepSetMaxStep");
    }
  }
  if (on_sample) on_sample(to_state(sys, x0.t, S.y));
  std::vector<double> outs;
  for (double ts : sample_times)
    if (ts > x0.t && ts < t_end) outs.push_back(ts);
  std::sort(outs.begin(), outs.end());
  outs.push_back(t_end);
  double t = x0.t;
  for (double tout : outs) {
    if (tout <= t) continue;
    if (opt.land_on_outputs) {
      if (S.cvode) check_flag(CVodeSetStopTime(S.mem, tout), "CVodeSetStopTime");
      else check_flag(ARKStepSetStopTime(S.mem, tout), "ARKStepSetStopTime");
    }
    const int flag = S.cvode ? CVode(S.mem, tout, S.y, &t, CV_NORMAL) : ARKStepEvolve(S.mem, tout, S.y, &t, ARK_NORMAL);
    if (flag < 0) {
      res.complete = false;
      res.message = !c.error.empty()
                        ? c.error
                        : msg("t = ", t, ": the integrator ", method_name(opt.method), " stopped with SUNDIALS flag ",
                              flag, S.cvode ? " (CVODE)" : " (ARKODE)",
                              flag == -1 ? ": too many steps (max_steps)" : "",
                              flag == -3 || flag == -4 ? ": repeated error-test or convergence failures (step too small)" : "");
      if (t > x0.t) res.final_state = to_state(sys, t, S.y);  // last successful step
      break;
    }
    res.final_state = to_state(sys, t, S.y);
    if (on_sample && tout < t_end) on_sample(res.final_state);
  }
  if (res.complete && on_sample) on_sample(res.final_state);
  // statistics
  long nfe = 0, nfi = 0, netf = 0, nje = 0, nfeLS = 0, nni = 0, ncf = 0;
  double hlast = 0;
  if (S.cvode) {
    CVodeGetNumSteps(S.mem, &st.steps);
    CVodeGetNumRhsEvals(S.mem, &nfe);
    CVodeGetNumErrTestFails(S.mem, &netf);
    CVodeGetNumJacEvals(S.mem, &nje);
    CVodeGetNumLinRhsEvals(S.mem, &nfeLS);
    CVodeGetNumNonlinSolvIters(S.mem, &nni);
    CVodeGetNumNonlinSolvConvFails(S.mem, &ncf);
    CVodeGetLastStep(S.mem, &hlast);
    st.rhs_evaluations = nfe + nfeLS + c.jacobian_evaluations_of_f;
  } else {
    ARKStepGetNumSteps(S.mem, &st.steps);
    ARKStepGetNumRhsEvals(S.mem, &nfe, &nfi);
    ARKStepGetNumErrTestFails(S.mem, &netf);
    ARKStepGetLastStep(S.mem, &hlast);
    if (opt.method == Method::FixedDirk) {
      ARKStepGetNumJacEvals(S.mem, &nje);
      ARKStepGetNumLinRhsEvals(S.mem, &nfeLS);
      ARKStepGetNumNonlinSolvIters(S.mem, &nni);
      ARKStepGetNumNonlinSolvConvFails(S.mem, &ncf);
    }
    st.rhs_evaluations = nfe + nfi + nfeLS + c.jacobian_evaluations_of_f;
  }
  st.rejected_steps = netf + ncf;
  st.jacobian_evaluations = nje;
  st.jacobian_rhs_evaluations = nfeLS + c.jacobian_evaluations_of_f;
  st.nonlinear_iterations = nni;
  st.nonlinear_failures = ncf;
  st.last_step = hlast;
  st.mean_step = st.steps > 0 ? (res.final_state.t - x0.t) / st.steps : 0;
  if (opt.method == Method::ArkodeErk && st.omega_max > 0 && st.steps > 100) {
    // Heuristic: an accuracy-limited explicit step resolves the motion that is
    // excited; h * omega_max near the stability bound (~2-3 for these
    // tables), with rejections, means the step is set by stability.
    const double hw = st.mean_step * st.omega_max;
    if (hw > 1.0) {
      st.stiff = true;
      st.note = msg("explicit integrator: mean step ", st.mean_step, " s x highest linearised frequency ",
                    st.omega_max, " rad/s = ", hw, " (", st.rejected_steps, " rejected of ", st.steps,
                    "): the step is set by stability, the problem is stiff; use cvode-bdf");
    }
  }
  return res;
}

}  // namespace fmbd::multibody
