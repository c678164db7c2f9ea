#include "io/output.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <random>

#include "core/error.hpp"
#include "io/reader.hpp"
#include "io/temporaries.hpp"

namespace aniso::io_detail {

std::string temporary_path_for(const std::string& final_path) {
  const std::size_t slash = final_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : final_path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? final_path : final_path.substr(slash + 1);
  const std::string ext = extension_of(name);
  const std::string stem = name.substr(0, name.size() - ext.size());
  // Random suffix: two writers of the same destination (or a stale temporary from a killed run)
  // never collide, without any process-wide counter.
  std::random_device rd;
  const unsigned long long r = (static_cast<unsigned long long>(rd()) << 32) ^ rd();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", r);
  // Keep the original extension at the end (case preserved) so writers that dispatch on it work.
  return dir + "." + stem + ".tmp-" + hex + name.substr(stem.size());
}

OutputFile::OutputFile(const std::string& final_path) : final_path_(final_path), buf_(kBuffer) {
  // A batch's temporary is already one: written directly (no temporary of a temporary).
  own_temp_ = !is_registered_temporary(final_path);
  temp_path_ = own_temp_ ? temporary_path_for(final_path) : final_path;
  if (own_temp_) slot_ = register_temporary(temp_path_, final_path);
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (!file_) {
    const std::string why = std::strerror(errno);
    unregister_temporary(slot_);
    throw InputError(user_path(final_path_), 0, "cannot create output file: " + why);
  }
}

OutputFile::~OutputFile() {
  if (committed_) return;
  if (file_) std::fclose(file_);
  if (own_temp_) {
    std::remove(temp_path_.c_str());
    unregister_temporary(slot_);
  }
}

void OutputFile::write_raw(const char* p, std::size_t n) {
  if (failed_ || n == 0) return;
  if (std::fwrite(p, 1, n, file_) != n) failed_ = true;
  flushed_ += n;
}

void OutputFile::flush() {
  write_raw(buf_.data(), used_);
  used_ = 0;
}

void OutputFile::put_int(long long v) {
  make_room(24);
  const auto r = std::to_chars(buf_.data() + used_, buf_.data() + kBuffer, v);
  used_ = static_cast<std::size_t>(r.ptr - buf_.data());
}

void OutputFile::put_real(double v) {
  make_room(32);
  const auto r = std::to_chars(buf_.data() + used_, buf_.data() + kBuffer, v);
  used_ = static_cast<std::size_t>(r.ptr - buf_.data());
}

void OutputFile::put_bytes(const void* p, std::size_t n) {
  const char* c = static_cast<const char*>(p);
  if (n > kBuffer) {
    flush();
    write_raw(c, n);
    return;
  }
  make_room(n);
  std::memcpy(buf_.data() + used_, c, n);
  used_ += n;
}

void OutputFile::commit() {
  flush();
  const int close_status = std::fclose(file_);
  file_ = nullptr;
  if (failed_ || close_status != 0)
    throw InputError(user_path(final_path_), 0, "write failed (disk full or I/O error)");
  if (own_temp_) {
    if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0)
      throw InputError(final_path_, 0, std::string("cannot rename the temporary output onto it: ") +
                                           std::strerror(errno));
    unregister_temporary(slot_);
  }
  committed_ = true;
}

}  // namespace aniso::io_detail
