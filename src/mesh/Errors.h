// Typed failures of the core. The programs map them to exit codes
// (InvalidInput: 1, SolverFailure and other internal errors: 3).
#pragma once

#include <stdexcept>
#include <string>

namespace plush {

/// The input (a file or a mesh) cannot be used; the message says why,
/// how many elements are affected and gives one example.
class InvalidInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The user stopped a run (the workbench's Cancel); nothing is wrong.
class Cancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical step failed on input that passed the checks.
class SolverFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace plush
