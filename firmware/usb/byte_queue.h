// A fixed-capacity ring of bytes between the USB stack and the session. Static storage, bounded
// copies; writes beyond the free space are cut and the caller told how much went in.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace radbake::fw::usb {

template <size_t Capacity>
class ByteQueue {
 public:
  size_t size() const { return count_; }
  size_t space() const { return Capacity - count_; }
  void clear() { head_ = 0, count_ = 0; }

  // Appends up to `length` bytes; returns how many fitted.
  size_t push(const uint8_t* bytes, size_t length) {
    const size_t n = length < space() ? length : space();
    for (size_t k = 0; k < n; ++k) data_[(head_ + count_ + k) % Capacity] = bytes[k];
    count_ += n;
    return n;
  }

  // Removes up to `capacity` bytes into out; returns how many.
  size_t pop(uint8_t* out, size_t capacity) {
    const size_t n = capacity < count_ ? capacity : count_;
    for (size_t k = 0; k < n; ++k) out[k] = data_[(head_ + k) % Capacity];
    head_ = (head_ + n) % Capacity;
    count_ -= n;
    return n;
  }

 private:
  uint8_t data_[Capacity];
  size_t head_ = 0;
  size_t count_ = 0;
};

}  // namespace radbake::fw::usb
