#pragma once
/// Internal to src/io: a buffered output file that appears whole or not at all.
///
/// OutputFile writes to a temporary file in the destination's directory (same extension, so that
/// nested writers that dispatch on the extension still work) and renames it onto the destination
/// in commit(). If commit() is never reached (an exception, a full disk) the destructor removes
/// the temporary, so a reader of the destination never sees half a file.
///
/// Numbers are formatted with std::to_chars: the shortest decimal string that reads back to the
/// same double (round-trip exact, like %.17g but shorter and several times faster).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace aniso::io_detail {

/// A fresh temporary path beside `final_path`: "<dir>/.<name>.tmp-<random><ext>".
std::string temporary_path_for(const std::string& final_path);

class OutputFile {
 public:
  explicit OutputFile(const std::string& final_path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& path() const { return final_path_; }

  void put(std::string_view s) {
    if (used_ + s.size() > kBuffer) flush();
    if (s.size() > kBuffer) {
      write_raw(s.data(), s.size());
      return;
    }
    for (char c : s) buf_[used_++] = c;
  }
  void put(char c) {
    if (used_ + 1 > kBuffer) flush();
    buf_[used_++] = c;
  }
  void put_int(long long v);
  /// Shortest round-trip decimal form of v.
  void put_real(double v);
  /// Raw bytes (binary formats, native little-endian order).
  void put_bytes(const void* p, std::size_t n);
  void put_i32(std::int32_t v) { put_bytes(&v, 4); }
  void put_i64(std::int64_t v) { put_bytes(&v, 8); }
  void put_f64(double v) { put_bytes(&v, 8); }

  /// Bytes written so far.
  std::uint64_t written() const { return flushed_ + used_; }

  /// Flushes, closes and renames onto the destination. Throws InputError on any I/O failure.
  void commit();

 private:
  static constexpr std::size_t kBuffer = 1 << 20;
  void flush();
  void write_raw(const char* p, std::size_t n);
  void make_room(std::size_t n) {
    if (used_ + n > kBuffer) flush();
  }

  std::string final_path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buf_;
  std::size_t used_ = 0;
  std::uint64_t flushed_ = 0;
  bool failed_ = false;
  bool committed_ = false;
  bool own_temp_ = true;  ///< false: the destination is a batch's temporary, written directly
  int slot_ = -1;         ///< in the temporaries' registry
};

}  // namespace aniso::io_detail
