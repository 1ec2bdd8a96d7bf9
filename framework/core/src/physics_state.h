#pragma once
// A byte buffer written and read field by field, for the physics checkpoint:
// exact bytes of Bullet's state, so a restored world steps as the saved one.
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace ves::core {

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    // Bullet's math types declare copy operations but hold only floats.
    static_assert(std::is_standard_layout_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void putBytes(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& in) : in_(in) {}
  template <class T>
  T get() {
    static_assert(std::is_standard_layout_v<T>);
    T v;
    getBytes(&v, sizeof v);
    return v;
  }
  void getBytes(void* p, std::size_t n) {
    if (at_ + n > in_.size()) throw std::runtime_error("the physics state is cut short");
    std::memcpy(p, in_.data() + at_, n);
    at_ += n;
  }
  bool done() const { return at_ == in_.size(); }
  // Whether `items` records of at least `bytesEach` bytes can still follow:
  // a count read from damaged bytes is checked with this before anything is
  // allocated for it, so no input can ask for gigabytes.
  bool canHold(std::size_t items, std::size_t bytesEach) const { return items <= (in_.size() - at_) / bytesEach; }

 private:
  const std::string& in_;
  std::size_t at_ = 0;
};

}  // namespace ves::core
