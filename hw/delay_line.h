// A fixed delay in ticks: what is pushed now comes out `delay` pushes later.
// hwsim's realities use it for command and state latency, both counted in
// ticks of the hand loop (hand.rate), as a real link's buffering is.
#ifndef T2M_HW_DELAY_LINE_H_
#define T2M_HW_DELAY_LINE_H_

#include <deque>
#include <stdexcept>
#include <utility>

namespace t2m::hw {

template <typename T>
class DelayLine {
 public:
  explicit DelayLine(int delay = 0) : delay_(delay) {
    if (delay < 0) throw std::invalid_argument("DelayLine: negative delay");
  }

  // Pushes this tick's item; returns the item pushed `delay` ticks ago, or
  // nullptr while the line is still filling (the first `delay` ticks).
  const T* Push(T item) {
    items_.push_back(std::move(item));
    if (static_cast<int>(items_.size()) > delay_ + 1) items_.pop_front();
    return static_cast<int>(items_.size()) == delay_ + 1 ? &items_.front()
                                                         : nullptr;
  }
  void Clear() { items_.clear(); }
  int delay() const { return delay_; }

 private:
  int delay_;
  std::deque<T> items_;
};

}  // namespace t2m::hw

#endif  // T2M_HW_DELAY_LINE_H_
