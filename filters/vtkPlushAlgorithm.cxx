#include "vtkPlushAlgorithm.h"

#include "mesh/Errors.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPolyData.h>

#include <chrono>

void vtkPlushAlgorithm::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ExecutionCount: " << this->ExecutionCount << "\n";
  os << indent << "LastExecutionSeconds: " << this->LastExecutionSeconds << "\n";
  os << indent << "ErrorKind: " << this->ErrorKind << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}

int vtkPlushAlgorithm::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                   vtkInformationVector* outputVector) {
  const auto start = std::chrono::steady_clock::now();
  ++this->ExecutionCount;
  this->ErrorKind = NoError;
  this->ErrorMessage.clear();
  this->CurrentInputs = inputVector;
  vtkPolyData* input = this->GetInputPolyData(0);
  bool emptyInput = false;
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port) {
    vtkPolyData* in = this->GetInputPolyData(port);
    if (in && in->GetNumberOfPoints() == 0 && this->NeedsPoints(port)) emptyInput = true;
  }
  if (this->CancelFlag && this->CancelFlag->load()) {
    this->ErrorKind = CancelledError;
    this->ErrorMessage = "cancelled";
    for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
      vtkPolyData::GetData(outputVector, port)->Initialize();
  } else if (emptyInput && this->SkipsEmptyInput()) {
    for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
      vtkPolyData::GetData(outputVector, port)->Initialize();
  } else {
    try {
      this->Execute(input, outputVector);
    } catch (const plush::InvalidInput& e) {
      this->ErrorKind = InvalidInputError;
      this->ErrorMessage = e.what();
    } catch (const plush::Cancelled& e) {
      this->ErrorKind = CancelledError;
      this->ErrorMessage = e.what();
    } catch (const std::exception& e) {
      this->ErrorKind = InternalError;
      this->ErrorMessage = std::string(this->GetClassName()) + ": " + e.what();
    }
    if (this->ErrorKind != NoError)
      for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
        vtkPolyData::GetData(outputVector, port)->Initialize();
  }
  this->CurrentInputs = nullptr;
  this->LastExecutionSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Failures are reported through ErrorKind; returning 0 would only make the
  // executive print a second, less helpful message.
  return 1;
}

vtkPolyData* vtkPlushAlgorithm::GetInputPolyData(int port) {
  if (!this->CurrentInputs || port >= this->GetNumberOfInputPorts()) return nullptr;
  return vtkPolyData::GetData(this->CurrentInputs[port]);
}
