// Exceptions for misuse and bad input; the CLI catches them once and maps them to sysexits codes.
//   throw DataError("g.json: bars[3] (0,0,0)-(2,0,0): not a lattice bar");
//   catch (const Error& e) { return e.exitCode(); }
#pragma once

#include <stdexcept>
#include <string>

namespace trussmorph {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  virtual int exitCode() const noexcept = 0;
};

// Bad command-line usage (sysexits EX_USAGE).
class UsageError : public Error {
 public:
  using Error::Error;
  int exitCode() const noexcept override { return 64; }
};

// Input that exists but is malformed or invalid (EX_DATAERR).
class DataError : public Error {
 public:
  using Error::Error;
  int exitCode() const noexcept override { return 65; }
};

// An input file that cannot be opened (EX_NOINPUT).
class MissingInputError : public Error {
 public:
  using Error::Error;
  int exitCode() const noexcept override { return 66; }
};

// An output file that cannot be written (EX_CANTCREAT).
class OutputError : public Error {
 public:
  using Error::Error;
  int exitCode() const noexcept override { return 73; }
};

}  // namespace trussmorph
