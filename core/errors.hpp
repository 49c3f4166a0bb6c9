#pragma once
// The error types every stage throws. The CLI turns each into one message and an exit code, so a
// bad input never ends in a crash: InputError, ConfigError and TopologyError exit with 2.
// The library's façade (include/featureatlas/featureatlas.hpp) throws the same types.

#include <stdexcept>
#include <string>

namespace fa {

//! Base of all featureatlas errors.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

//! The input file is missing, unreadable, malformed or describes an unusable mesh.
class InputError : public Error {
 public:
  using Error::Error;
};

//! A configuration file, key, value or plug-in name is invalid.
class ConfigError : public Error {
 public:
  using Error::Error;
};

//! A surface does not have the topology an algorithm requires (not a disk, not manifold, ...).
class TopologyError : public Error {
 public:
  using Error::Error;
};

//! A numerical solve failed (singular system, no convergence).
class SolverError : public Error {
 public:
  using Error::Error;
};

//! The caller asked the run to stop (its progress callback returned false). Stages let it pass:
//! none catches it to fall back on something else, as they do with a SolverError.
class CancelledError : public Error {
 public:
  using Error::Error;
};

//! A run went past a limit it was given (--time-limit, --memory-limit); the CLI exits with 3.
class ResourceLimitError : public Error {
 public:
  using Error::Error;
};

}  // namespace fa
