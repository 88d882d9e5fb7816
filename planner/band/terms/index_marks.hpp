#pragma once
// A set of pose indices kept as bits of 64-bit words and visited in
// increasing order: the time-to-collision and visibility terms mark, two
// poses at a time, the poses where a person can cost at all, then visit
// only those, in the order the loop over every pose would have met them (so
// costs and gradients add up in the same order, bit for bit).

#include <algorithm>
#include <cstdint>
#include <vector>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace lookout::planner {

class IndexMarks {
 public:
  // Room for indices [0, size), none marked. Up to kStackIndices without an
  // allocation.
  explicit IndexMarks(int size) : words_((size + 63) / 64) {
    if (words_ > kStackWords) heap_.assign(static_cast<std::size_t>(words_), 0);
    data_ = words_ > kStackWords ? heap_.data() : stack_;
    for (int w = 0; w < words_; ++w) data_[w] = 0;
  }
  IndexMarks(const IndexMarks&) = delete;
  IndexMarks& operator=(const IndexMarks&) = delete;

  void set(int index) { data_[index >> 6] |= std::uint64_t{1} << (index & 63); }
  // Marks [64 w, 64 w + 64) as the bits of `bits` (bit i: index 64 w + i).
  void setWord(int w, std::uint64_t bits) { data_[w] = bits; }
  void clear(int index) { data_[index >> 6] &= ~(std::uint64_t{1} << (index & 63)); }

  // f(index) for every marked index, in increasing order.
  template <class F>
  void forEach(F&& f) const {
    for (int w = 0; w < words_; ++w) {
      std::uint64_t bits = data_[w];
      while (bits != 0) {
        f(w * 64 + __builtin_ctzll(bits));
        bits &= bits - 1;
      }
    }
  }

  static constexpr int kStackIndices = 256;

 private:
  static constexpr int kStackWords = kStackIndices / 64;
  int words_;
  std::uint64_t stack_[kStackWords];
  std::vector<std::uint64_t> heap_;
  std::uint64_t* data_;
};

// Marks every index k in [1, size) with !(squared[k] > limit): those a loop
// skipping "squared[k] > limit" would not skip. Two at a time where SSE2 is
// there (index 0 is compared too, so that pairs never straddle two words,
// then unmarked).
inline void markNotBeyond(const double* squared, int size, double limit, IndexMarks& marks) {
  for (int w = 0; w * 64 < size; ++w) {
    const int end = std::min(size, w * 64 + 64);
    std::uint64_t bits = 0;
    int k = w * 64;
#ifdef __SSE2__
    const __m128d l = _mm_set1_pd(limit);
    for (; k + 1 < end; k += 2) {
      bits |= static_cast<std::uint64_t>(_mm_movemask_pd(_mm_cmpngt_pd(_mm_loadu_pd(squared + k), l))) << (k & 63);
    }
#endif
    for (; k < end; ++k) bits |= static_cast<std::uint64_t>(!(squared[k] > limit)) << (k & 63);
    marks.setWord(w, bits);
  }
  marks.clear(0);
}

}  // namespace lookout::planner
