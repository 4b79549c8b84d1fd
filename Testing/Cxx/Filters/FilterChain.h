// The three filters as one pipeline over a label image, as the pieces tests run them
// (TestPieces.cxx in one process, Testing/MPI/TestPiecesMPI.cxx over MPI ranks).
#ifndef mmtest_FilterChain_h
#define mmtest_FilterChain_h

#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include <vtkImageData.h>
#include <vtkNew.h>

namespace mmtest
{
struct FilterChain
{
  vtkNew<vtkMultiMaterialMarchingCubes> Extract;
  vtkNew<vtkMultiMaterialSmooth> Smooth;
  vtkNew<vtkMultiMaterialDecimate> Decimate;

  FilterChain(vtkImageData* image, int iterations, double target)
  {
    this->Extract->SetInputData(image);
    this->Smooth->SetInputConnection(this->Extract->GetOutputPort());
    this->Smooth->SetNumberOfIterations(iterations);
    this->Decimate->SetInputConnection(this->Smooth->GetOutputPort());
    this->Decimate->SetTargetReduction(target);
  }
};
}

#endif
