#include "model/sundials_handles.h"

#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <stdexcept>

namespace t2m::model {

SunContext::SunContext() {
  if (SUNContext_Create(nullptr, &context_) != 0 || !context_)
    throw std::runtime_error("SUNContext_Create failed");
}
SunContext::~SunContext() { SUNContext_Free(&context_); }

SunVector::SunVector(int size, SUNContext context)
    : vector_(N_VNew_Serial(size, context)) {
  if (!vector_) throw std::runtime_error("N_VNew_Serial failed");
}
SunVector::~SunVector() { N_VDestroy(vector_); }

SunBandMatrix::SunBandMatrix(int size, int bandwidth, SUNContext context)
    : matrix_(::SUNBandMatrix(size, bandwidth, bandwidth, context)) {
  if (!matrix_) throw std::runtime_error("SUNBandMatrix failed");
}
SunBandMatrix::~SunBandMatrix() { SUNMatDestroy(matrix_); }

SunBandSolver::SunBandSolver(N_Vector y, SUNMatrix a, SUNContext context)
    : solver_(SUNLinSol_Band(y, a, context)) {
  if (!solver_) throw std::runtime_error("SUNLinSol_Band failed");
}
SunBandSolver::~SunBandSolver() { SUNLinSolFree(solver_); }

CvodeMemory::CvodeMemory(SUNContext context)
    : memory_(CVodeCreate(CV_BDF, context)) {
  if (!memory_) throw std::runtime_error("CVodeCreate failed");
}
CvodeMemory::~CvodeMemory() { CVodeFree(&memory_); }

}  // namespace t2m::model
