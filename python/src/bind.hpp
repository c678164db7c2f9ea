#pragma once
/// The pieces of the `aniso._aniso` extension, one file each (module.cpp puts them together),
/// and what they share: keyword options read with their names checked, and the library's Log
/// captured so that its warnings become Python warnings.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "core/log.hpp"

namespace aniso::py {

namespace pyb = pybind11;

void bind_mesh(pyb::module_& m);
void bind_io(pyb::module_& m);
void bind_adapt(pyb::module_& m);
void bind_metric(pyb::module_& m);
void bind_solve(pyb::module_& m);

/// Keyword options of one function: each read by name and type; finish() refuses the names no
/// one read ("adapt: unknown option 'hgradd'"), so that a typo is never silently ignored.
class Options {
 public:
  Options(const pyb::kwargs& kw, std::string function);
  bool has(const char* name) const;
  void number(const char* name, double* out);
  void integer(const char* name, int* out);
  void flag(const char* name, bool* out);
  void text(const char* name, std::string* out, const std::vector<std::string>& allowed = {});
  /// A callable (or None: left empty).
  void callable(const char* name, pyb::object* out);
  /// The value as given (an empty handle when absent), for options of several types.
  pyb::handle raw(const char* name) { return take(name); }
  void finish() const;

 private:
  pyb::handle take(const char* name);
  std::map<std::string, pyb::handle> left_;
  std::string function_;
};

/// The library's messages during one call: collected in memory (the call may run without the
/// GIL), then warnings as aniso.AnisoWarning and the rest on sys.stderr, by the caller, with
/// the GIL held.
class CapturedLog {
 public:
  explicit CapturedLog(int verbosity);
  ~CapturedLog();
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  Log log;
  /// Emits what was collected (GIL held); called once, also by the destructor if not yet.
  void emit();

 private:
  char* buffer_ = nullptr;
  size_t size_ = 0;
  bool emitted_ = false;
};

}  // namespace aniso::py
