// Eigen-stage performance on the SRMS upper boom shell tube (issue 3 item 5).
//
// The tube of meshes/srms/upper_arm_shell.yaml (its mesh, material, wall and
// rigid rings; the housings are left out: they change no DOF count) clamped at
// the inboard ring: the ring is tied to S by the spec's rigid link and S is
// fixed. Three mesh densities of about 20k, 100k and 400k DOFs (nearly square
// quads: n_along / n_around ~ length / circumference = 6.19), each for the
// lowest 20 modes and for all modes below 1000 Hz.
//
// Per case: wall and CPU time and peak memory of the stages assembly
// (fem::assemble), reduction (build_reduction, T^T K T, T^T M T) and the eigen
// stage (fem::solve_eigen: Sturm count, factorisation and Lanczos as it
// reports them), then the floor: one factorisation of K - sigma M plus one
// forward-backward solve per Lanczos basis vector the eigen stage used (its
// operator_applications: every solve it made, start vectors and probes
// included). Both are measured --reps times (default 2), alternately, and the
// cheapest of each (by CPU) kept: other work on a shared machine slows either
// by 10-30 %. The target is eigen / floor <= 1.5, in CPU time.
//
// Peak memory per stage is VmHWM of /proc/self/status after resetting it
// (writing 5 to /proc/self/clear_refs) at the stage's start, so it is the
// process's resident peak during that stage, everything alive included;
// ru_maxrss is the process's peak so far. Run one mesh size per process for
// clean peaks: --benchmark_filter=/20k/ (see tools/bench/README.md).
// A markdown table of every case run is printed after Google Benchmark's own.
// Flags besides Google Benchmark's: --spec=PATH, --shift=SIGMA (fixed shift,
// experiments), --reps=N (default 2).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/cholmod_factor.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"
#include "modes/component_spec.hpp"

namespace {

using namespace fmbd;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// ---- memory ----------------------------------------------------------------

double status_mib(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;  // kB
  return 0;
}
double hwm_mib() { return status_mib("VmHWM"); }
double maxrss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // kB on Linux
}
// Resets VmHWM to the current RSS (Linux >= 4.0); false if not permitted.
bool reset_peak() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

// CPU time of the process (all threads): robust where the 2 cores are shared
// with other work, when wall times are not.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// A stage's wall time, CPU time and resident peak.
struct Stage {
  double seconds = 0;
  double cpu = 0;
  double peak_mib = 0;
  long page_faults = 0;  // minor faults: first touches of fresh memory (~15 us each on a VM)
};
long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}
template <class F>
Stage run_stage(F&& f) {
  reset_peak();
  const auto t0 = Clock::now();
  const double c0 = cpu_seconds();
  const long f0 = minor_faults();
  f();
  return {seconds_since(t0), cpu_seconds() - c0, hwm_mib(), minor_faults() - f0};
}

// ---- the tube ----------------------------------------------------------------

struct MeshSize {
  const char* name;
  int n_around;  // quads around (multiple of 4)
  int n_along;   // quads along
};
// 6 n_around (n_along + 1) DOFs before the clamp (the ring's 6 n_around leave).
const MeshSize kSizes[] = {{"20k", 24, 140}, {"100k", 52, 320}, {"400k", 104, 640}};

struct Request {
  const char* name;
  int num_modes;
  double cutoff_hz;
};
const Request kRequests[] = {{"modes20", 20, 0.0}, {"cutoff1000Hz", 0, 1000.0}};

// --spec=PATH, else the spec beside this source file (CMake compiles it by its full path).
std::string g_spec_path;
double g_shift = 0;  // --shift=SIGMA: a fixed shift for the eigen stage (experiments); 0: automatic
int g_reps = 2;      // --reps=N: eigen stage and floor each run N times, alternately; the cheapest kept
std::string default_spec_path() {
  const std::string here = __FILE__, tail = "tools/bench/shell_bench.cpp";
  const std::string root = here.size() > tail.size() ? here.substr(0, here.size() - tail.size()) : "";
  return root + "meshes/srms/upper_arm_shell.yaml";
}
const std::string& spec_path() { return g_spec_path; }

// The spec's tube alone: its shell set and rigid rings, no housings.
fem::Model tube_model(const MeshSize& size) {
  const modes::ComponentSpec spec = modes::read_component_spec(spec_path());
  fem::MeshOptions opt = spec.mesh_options;
  opt.parameters["n_around"] = size.n_around;
  opt.parameters["n_along_upper"] = size.n_along;
  fem::ModelRecipe recipe = spec.recipe;
  recipe.masses.clear();
  return fem::build_model(fem::read_mesh(spec.mesh_path, opt), recipe);
}

// ---- one case ----------------------------------------------------------------

struct Row {
  std::string mesh, request;
  int dofs = 0, reduced = 0;
  long nnz_K = 0, nnz_L = 0;
  int modes = 0;
  double f_max_hz = 0;
  int factorizations = 0, ops = 0, iterations = 0, sturm = -1;
  Stage assembly, reduction, eigen, floor;
  double eigen_factor_s = 0, eigen_lanczos_s = 0, eigen_solves_s = 0, eigen_sturm_s = 0;
  double eigen_factor_cpu = 0, eigen_lanczos_cpu = 0, eigen_sturm_cpu = 0;
  double floor_factor_s = 0, floor_solves_s = 0;
  double maxrss = 0;
  std::string error;
};
std::vector<Row> g_rows;

void BM_ShellTube(benchmark::State& state, MeshSize size, Request request) {
  Row row;
  row.mesh = size.name;
  row.request = request.name;
  for (auto _ : state) {
    try {
      const fem::Model model = tube_model(size);
      row.dofs = model.num_dofs();
      fem::SystemMatrices KM;
      row.assembly = run_stage([&] { KM = fem::assemble(model); });

      fem::Reduction red;
      fem::SparseMatrix Kr, Mr;
      row.reduction = run_stage([&] {
        red = fem::build_reduction(model, {fem::NodeCondition::fixed(model.node_set("S").front(), "S")});
        Kr = red.T.transpose() * KM.K * red.T;
        Mr = red.T.transpose() * KM.M * red.T;
      });
      KM = {};  // the full matrices are not needed by the eigen stage
      row.reduced = red.num_reduced;
      row.nnz_K = Kr.nonZeros();

      fem::EigenRequest req;
      req.num_modes = request.num_modes;
      req.cutoff_hz = request.cutoff_hz;
      req.expected_rigid = red.expected_rigid_modes;
      req.shift = g_shift;
      req.progress = [](const std::string& s) { std::cerr << "  " << s << "\n"; };
      // The eigen stage and the floor, alternately, g_reps times each; the
      // cheapest (by CPU) of each is kept.
      double sigma = 0;
      for (int rep = 0; rep < g_reps; ++rep) {
        Row r = row;
        r.eigen = run_stage([&] {
          const fem::EigenSolution sol = fem::solve_eigen(Kr, Mr, req);
          sigma = sol.shift;
          r.modes = static_cast<int>(sol.omega2.size());
          r.f_max_hz = sol.frequency_hz().maxCoeff();
          r.factorizations = sol.factorizations;
          r.ops = sol.operator_applications;
          r.iterations = sol.lanczos_iterations;
          r.nnz_L = sol.factor_nonzeros;
          r.eigen_factor_s = sol.seconds_factorization;
          r.eigen_lanczos_s = sol.seconds_lanczos;
          r.eigen_solves_s = sol.seconds_solves;
          r.eigen_sturm_s = sol.seconds_sturm;
          r.eigen_factor_cpu = sol.cpu_seconds_factorization;
          r.eigen_lanczos_cpu = sol.cpu_seconds_lanczos;
          r.eigen_sturm_cpu = sol.cpu_seconds_sturm;
          r.sturm = sol.sturm_count;
        });
        if (rep == 0 || r.eigen.cpu < row.eigen.cpu) {
          const Stage floor = row.floor;
          const double ff = row.floor_factor_s, fs = row.floor_solves_s;
          row = r;
          row.floor = floor;
          row.floor_factor_s = ff;
          row.floor_solves_s = fs;
        }

        // The floor: one factorisation at the shift used, one solve per basis vector.
        double factor_s = 0, solves_s = 0;
        const Stage st = run_stage([&] {
          auto t0 = Clock::now();
          fem::CholmodFactor factor;
          factor.cholmod().print = 0;
          const int bad = factor.factor(fem::SparseMatrix(Kr - sigma * Mr));
          FMBD_CHECK(bad < 0, "floor factorisation failed at reduced DOF ", bad);
          factor_s = seconds_since(t0);
          std::mt19937 gen(1);
          std::normal_distribution<double> nd;
          Eigen::VectorXd x(Kr.rows());
          for (int i = 0; i < x.size(); ++i) x(i) = nd(gen);
          t0 = Clock::now();
          for (int k = 0; k < row.ops; ++k) {
            Eigen::VectorXd y = factor.solve(x);
            x = y / y.norm();
          }
          benchmark::DoNotOptimize(x.data());
          solves_s = seconds_since(t0);
        });
        if (rep == 0 || st.cpu < row.floor.cpu) {
          row.floor = st;
          row.floor_factor_s = factor_s;
          row.floor_solves_s = solves_s;
        }
      }
    } catch (const std::exception& e) {
      row.error = e.what();
      state.SkipWithError(e.what());
    }
  }
  row.maxrss = maxrss_mib();
  state.counters["dofs"] = row.reduced;
  state.counters["nnz_K"] = static_cast<double>(row.nnz_K);
  state.counters["nnz_L"] = static_cast<double>(row.nnz_L);
  state.counters["modes"] = row.modes;
  state.counters["ops"] = row.ops;
  state.counters["assembly_s"] = row.assembly.seconds;
  state.counters["reduction_s"] = row.reduction.seconds;
  state.counters["factor_s"] = row.eigen_factor_s;
  state.counters["lanczos_s"] = row.eigen_lanczos_s;
  state.counters["eigen_s"] = row.eigen.seconds;
  state.counters["floor_s"] = row.floor.seconds;
  state.counters["ratio"] = row.floor.seconds > 0 ? row.eigen.seconds / row.floor.seconds : 0;
  state.counters["eigen_cpu_s"] = row.eigen.cpu;
  state.counters["floor_cpu_s"] = row.floor.cpu;
  state.counters["ratio_cpu"] = row.floor.cpu > 0 ? row.eigen.cpu / row.floor.cpu : 0;
  state.counters["peak_MiB"] = row.maxrss;
  state.counters["sturm_s"] = row.eigen_sturm_s;
  state.counters["eigen_faults"] = static_cast<double>(row.eigen.page_faults);
  state.counters["floor_faults"] = static_cast<double>(row.floor.page_faults);
  g_rows.push_back(row);
}

std::string fmt(double v, int digits = 2) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

void print_table(std::ostream& out) {
  out << "\n| mesh | request | DOFs (reduced) | nnz K | nnz L | modes (f max Hz) | Sturm count | fact. | solves "
         "| Lanczos runs / restarts | assembly s wall / CPU (MiB) | Sturm s wall / CPU | factorisation s wall / CPU "
         "| Lanczos s wall / CPU (solves wall) | eigen s wall / CPU (MiB) | floor s wall / CPU (MiB) "
         "| = factor + solves s wall | eigen / floor wall | eigen / floor CPU | ru_maxrss MiB |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : g_rows) {
    if (!r.error.empty()) {
      out << "| " << r.mesh << " | " << r.request << " | " << r.reduced << " | failed: " << r.error << " |\n";
      continue;
    }
    out << "| " << r.mesh << " | " << r.request << " | " << r.reduced << " | " << r.nnz_K << " | " << r.nnz_L
        << " | " << r.modes << " (" << fmt(r.f_max_hz, 1) << ") | " << (r.sturm >= 0 ? std::to_string(r.sturm) : "-")
        << " | " << r.factorizations << " | " << r.ops << " | " << r.iterations << " | " << fmt(r.assembly.seconds)
        << " / " << fmt(r.assembly.cpu) << " (" << fmt(r.assembly.peak_mib, 0) << ") | "
        << (r.sturm >= 0 ? fmt(r.eigen_sturm_s) + " / " + fmt(r.eigen_sturm_cpu) : std::string("-")) << " | "
        << fmt(r.eigen_factor_s) << " / " << fmt(r.eigen_factor_cpu) << " | " << fmt(r.eigen_lanczos_s) << " / "
        << fmt(r.eigen_lanczos_cpu) << " (" << fmt(r.eigen_solves_s) << ") | " << fmt(r.eigen.seconds) << " / "
        << fmt(r.eigen.cpu) << " (" << fmt(r.eigen.peak_mib, 0) << ") | " << fmt(r.floor.seconds) << " / "
        << fmt(r.floor.cpu) << " (" << fmt(r.floor.peak_mib, 0) << ") | " << fmt(r.floor_factor_s) << " + "
        << fmt(r.floor_solves_s) << " | " << fmt(r.floor.seconds > 0 ? r.eigen.seconds / r.floor.seconds : 0)
        << " | " << fmt(r.floor.cpu > 0 ? r.eigen.cpu / r.floor.cpu : 0) << " | " << fmt(r.maxrss, 0) << " |\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (const MeshSize& s : kSizes)
    for (const Request& r : kRequests)
      benchmark::RegisterBenchmark((std::string("ShellTube/") + s.name + "/" + r.name).c_str(), BM_ShellTube, s, r)
          ->Iterations(1)
          ->Unit(benchmark::kSecond)
          ->UseRealTime();
  benchmark::Initialize(&argc, argv);
  g_spec_path = default_spec_path();
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--spec=", 0) == 0)
      g_spec_path = a.substr(7);
    else if (a.rfind("--shift=", 0) == 0)
      g_shift = std::stod(a.substr(8));
    else if (a.rfind("--reps=", 0) == 0)
      g_reps = std::max(1, std::stoi(a.substr(7)));
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::cerr << "spec: " << g_spec_path
            << ", shift: " << (g_shift == 0 ? std::string("automatic") : std::to_string(g_shift))
            << ", reps: " << g_reps << "\n";
  if (!reset_peak()) std::cerr << "warning: cannot reset VmHWM; stage peaks are process peaks so far\n";
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_table(std::cout);
  return 0;
}
