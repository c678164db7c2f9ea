#include <cstdlib>

#include "bind.hpp"
#include "core/error.hpp"

namespace aniso::py {

Options::Options(const pyb::kwargs& kw, std::string function) : function_(std::move(function)) {
  for (auto item : kw) left_[item.first.cast<std::string>()] = item.second;
}

bool Options::has(const char* name) const { return left_.count(name) > 0; }

pyb::handle Options::take(const char* name) {
  auto it = left_.find(name);
  if (it == left_.end()) return pyb::handle();
  pyb::handle h = it->second;
  left_.erase(it);
  return h;
}

void Options::number(const char* name, double* out) {
  pyb::handle h = take(name);
  if (!h || h.is_none()) return;
  if (pyb::isinstance<pyb::bool_>(h) || !pyb::hasattr(h, "__float__"))
    throw InputError(name, 0, "expected a number, got " + std::string(pyb::repr(h)));
  *out = pyb::float_(pyb::reinterpret_borrow<pyb::object>(h)).cast<double>();
}

void Options::integer(const char* name, int* out) {
  pyb::handle h = take(name);
  if (!h || h.is_none()) return;
  if (pyb::isinstance<pyb::bool_>(h) || !pyb::hasattr(h, "__index__"))
    throw InputError(name, 0, "expected an integer, got " + std::string(pyb::repr(h)));
  *out = pyb::int_(pyb::reinterpret_borrow<pyb::object>(h)).cast<int>();
}

void Options::flag(const char* name, bool* out) {
  pyb::handle h = take(name);
  if (!h || h.is_none()) return;
  if (!pyb::isinstance<pyb::bool_>(h)) throw InputError(name, 0, "expected True or False, got " + std::string(pyb::repr(h)));
  *out = h.cast<bool>();
}

void Options::text(const char* name, std::string* out, const std::vector<std::string>& allowed) {
  pyb::handle h = take(name);
  if (!h || h.is_none()) return;
  if (!pyb::isinstance<pyb::str>(h)) throw InputError(name, 0, "expected a string, got " + std::string(pyb::repr(h)));
  *out = h.cast<std::string>();
  if (allowed.empty()) return;
  for (const std::string& a : allowed)
    if (*out == a) return;
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "'" : ", '") + a + "'";
  throw InputError(name, 0, "'" + *out + "' is not one of " + list);
}

void Options::callable(const char* name, pyb::object* out) {
  pyb::handle h = take(name);
  if (!h || h.is_none()) return;
  if (!PyCallable_Check(h.ptr())) throw InputError(name, 0, "expected a callable, got " + std::string(pyb::repr(h)));
  *out = pyb::reinterpret_borrow<pyb::object>(h);
}

void Options::finish() const {
  if (left_.empty()) return;
  std::string names;
  for (const auto& p : left_) names += (names.empty() ? "'" : ", '") + p.first + "'";
  throw InputError(function_, 0, "unknown option " + names);
}

CapturedLog::CapturedLog(int verbosity) {
  log.verbosity = verbosity;
  log.out = open_memstream(&buffer_, &size_);
}

CapturedLog::~CapturedLog() {
  try {
    emit();
  } catch (...) {  // a warning filter raising during unwinding: the first exception wins
  }
  std::free(buffer_);
}

void CapturedLog::emit() {
  if (emitted_) return;
  emitted_ = true;
  if (!log.out) return;
  std::fclose(log.out);
  log.out = nullptr;
  if (!buffer_ || size_ == 0) return;
  const std::string text(buffer_, size_);
  pyb::object warn = pyb::module_::import("warnings").attr("warn");
  pyb::object category = pyb::module_::import("aniso._aniso").attr("AnisoWarning");
  pyb::object err = pyb::module_::import("sys").attr("stderr");
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.rfind("warning: ", 0) == 0)
      warn(line.substr(9), category, 2);
    else
      err.attr("write")(line + "\n");
  }
}

}  // namespace aniso::py
