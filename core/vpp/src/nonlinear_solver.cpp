#include "pasim/vpp/nonlinear_solver.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <memory>
#include <stdexcept>

namespace pasim::vpp {

namespace {
struct Problem {
  const std::function<bool(const Eigen::VectorXd&, Eigen::VectorXd&)>* residual;
  Eigen::VectorXd x, f;
  long evaluations = 0;
};

int kinsol_residual(N_Vector u, N_Vector fval, void* data) {
  auto* p = static_cast<Problem*>(data);
  const auto n = p->x.size();
  p->x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(u), n);
  ++p->evaluations;
  bool ok = false;
  try {
    ok = (*p->residual)(p->x, p->f) && p->f.size() == n && p->f.allFinite();
  } catch (...) {
    ok = false;
  }
  if (!ok) return 1;  // recoverable: KINSOL backtracks
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(fval), n) = p->f;
  return 0;
}

std::string describe(int flag) {
  switch (flag) {
    case KIN_SUCCESS: return "converged: residual within tolerance";
    case KIN_INITIAL_GUESS_OK: return "converged: the initial guess satisfies the equations";
    case KIN_STEP_LT_STPTOL: return "stopped: the step is below the step tolerance (may be a local minimum of |F|)";
    case KIN_LINESEARCH_NONCONV: return "failed: the line search could not reduce the residual";
    case KIN_MAXITER_REACHED: return "failed: maximum number of iterations";
    case KIN_MXNEWT_5X_EXCEEDED: return "failed: five steps of the maximum length in a row (diverging)";
    case KIN_LINESEARCH_BCFAIL: return "failed: the line search's beta condition failed repeatedly";
    case KIN_LINSOLV_NO_RECOVERY: return "failed: singular Jacobian";
    case KIN_SYSFUNC_FAIL: return "failed: the model could not be evaluated";
    case KIN_FIRST_SYSFUNC_ERR: return "failed: the model could not be evaluated at the initial guess";
    case KIN_REPTD_SYSFUNC_ERR: return "failed: the model could not be evaluated after repeated step cuts";
    default: return "failed: KINSOL error " + std::to_string(flag);
  }
}

template <class T, class D>
std::unique_ptr<T, D> own(T* p, D d) {
  if (!p) throw std::runtime_error("KINSOL: out of memory");
  return std::unique_ptr<T, D>(p, d);
}
}  // namespace

NonlinearResult solve_nonlinear(const std::function<bool(const Eigen::VectorXd&, Eigen::VectorXd&)>& residual,
                                const Eigen::VectorXd& x0, const NonlinearOptions& options) {
  const auto n = x0.size();
  NonlinearResult result;
  result.x = x0;
  Problem problem{&residual, x0, Eigen::VectorXd::Zero(n)};

  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("SUNDIALS: no context");
  const auto context = own(ctx, [](SUNContext c) { SUNContext_Free(&c); });
  const auto u = own(N_VNew_Serial(n, ctx), N_VDestroy);
  const auto su = own(N_VNew_Serial(n, ctx), N_VDestroy);
  const auto sf = own(N_VNew_Serial(n, ctx), N_VDestroy);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(u.get()), n) = x0;
  // KINSOL's scales multiply: D_u u should be of order 1.
  for (Eigen::Index i = 0; i < n; ++i) {
    const double us = options.unknown_scale.size() == n ? options.unknown_scale[i] : 1.0;
    const double fs = options.residual_scale.size() == n ? options.residual_scale[i] : 1.0;
    N_VGetArrayPointer(su.get())[i] = 1.0 / us;
    N_VGetArrayPointer(sf.get())[i] = 1.0 / fs;
  }
  void* mem = KINCreate(ctx);
  const auto kin = own(mem, [](void* m) { KINFree(&m); });
  const auto matrix = own(SUNDenseMatrix(n, n, ctx), SUNMatDestroy);
  const auto solver = own(SUNLinSol_Dense(u.get(), matrix.get(), ctx), SUNLinSolFree);
  if (KINInit(mem, kinsol_residual, u.get()) != KIN_SUCCESS || KINSetUserData(mem, &problem) != KIN_SUCCESS ||
      KINSetLinearSolver(mem, solver.get(), matrix.get()) != KIN_SUCCESS) {
    throw std::runtime_error("KINSOL: set-up failed");
  }
  KINSetFuncNormTol(mem, options.residual_tolerance);
  KINSetScaledStepTol(mem, options.step_tolerance);
  KINSetNumMaxIters(mem, options.max_iterations);
  if (options.max_step > 0.0) KINSetMaxNewtonStep(mem, options.max_step);
  KINSetMaxSetupCalls(mem, 1);  // a fresh Jacobian every iteration: few unknowns, robustness first
  KINSetErrHandlerFn(mem, [](int, const char*, const char*, char*, void*) {}, nullptr);  // results say it
  KINSetInfoHandlerFn(mem, [](const char*, const char*, char*, void*) {}, nullptr);

  const int flag = KINSol(mem, u.get(), KIN_LINESEARCH, su.get(), sf.get());
  long iterations = 0;
  KINGetNumNonlinSolvIters(mem, &iterations);
  result.iterations = iterations;
  result.x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(u.get()), n);
  Eigen::VectorXd f(n);
  const bool evaluated = residual(result.x, f) && f.allFinite();
  result.residual = evaluated ? f : Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  Eigen::VectorXd scaled = result.residual;
  for (Eigen::Index i = 0; i < n; ++i) scaled[i] *= N_VGetArrayPointer(sf.get())[i];
  result.residual_norm = evaluated ? scaled.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
  result.residual_evaluations = problem.evaluations + 1;
  result.converged = evaluated && (flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK ||
                                   (flag == KIN_STEP_LT_STPTOL && result.residual_norm <= options.residual_tolerance));
  result.message = describe(flag);
  return result;
}

}  // namespace pasim::vpp
