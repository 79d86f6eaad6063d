// RAII owners for the SUNDIALS handles the soft-finger model uses.
#ifndef T2M_MODEL_SUNDIALS_HANDLES_H_
#define T2M_MODEL_SUNDIALS_HANDLES_H_

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace t2m::model {

class SunContext {
 public:
  SunContext();
  ~SunContext();
  SunContext(const SunContext&) = delete;
  SunContext& operator=(const SunContext&) = delete;
  SUNContext get() const { return context_; }

 private:
  SUNContext context_ = nullptr;
};

class SunVector {
 public:
  SunVector(int size, SUNContext context);
  ~SunVector();
  SunVector(const SunVector&) = delete;
  SunVector& operator=(const SunVector&) = delete;
  N_Vector get() const { return vector_; }
  double* data() const { return N_VGetArrayPointer(vector_); }

 private:
  N_Vector vector_ = nullptr;
};

// A banded matrix; bandwidth 0 is a diagonal (what the bristle ODE needs).
class SunBandMatrix {
 public:
  SunBandMatrix(int size, int bandwidth, SUNContext context);
  ~SunBandMatrix();
  SunBandMatrix(const SunBandMatrix&) = delete;
  SunBandMatrix& operator=(const SunBandMatrix&) = delete;
  SUNMatrix get() const { return matrix_; }

 private:
  SUNMatrix matrix_ = nullptr;
};

class SunBandSolver {
 public:
  SunBandSolver(N_Vector y, SUNMatrix a, SUNContext context);
  ~SunBandSolver();
  SunBandSolver(const SunBandSolver&) = delete;
  SunBandSolver& operator=(const SunBandSolver&) = delete;
  SUNLinearSolver get() const { return solver_; }

 private:
  SUNLinearSolver solver_ = nullptr;
};

// CVODE integrator memory (BDF).
class CvodeMemory {
 public:
  explicit CvodeMemory(SUNContext context);
  ~CvodeMemory();
  CvodeMemory(const CvodeMemory&) = delete;
  CvodeMemory& operator=(const CvodeMemory&) = delete;
  void* get() const { return memory_; }

 private:
  void* memory_ = nullptr;
};

}  // namespace t2m::model

#endif  // T2M_MODEL_SUNDIALS_HANDLES_H_
