#pragma once
// A set of pose indices (or of people, for one pose) kept as bits of 64-bit
// words and visited in increasing order: the human-aware terms mark, two
// poses at a time, the pairs that can cost at all, then visit only those,
// in the order the loop over every pair would have met them (so costs and
// gradients add up in the same order, bit for bit).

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
  // Marks index when bit 0 of bits is set and index + 1 when bit 1 is (an
  // SSE2 movemask of two lanes).
  void setTwo(int index, int bits) {
    set(index, bits & 1);
    set(index + 1, (bits >> 1) & 1);
  }
  // Marks index when on (0 or 1).
  void set(int index, int on) { data_[index >> 6] |= static_cast<std::uint64_t>(on) << (index & 63); }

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

// Marks every index k in [from, size) with !(squared[k] > limit), two at a
// time where SSE2 is there: the indices a loop skipping "squared[k] > limit"
// would not skip.
inline void markNotBeyond(const double* squared, int from, int size, double limit, IndexMarks& marks) {
  int k = from;
#ifdef __SSE2__
  const __m128d l = _mm_set1_pd(limit);
  for (; k + 1 < size; k += 2) marks.setTwo(k, _mm_movemask_pd(_mm_cmpngt_pd(_mm_loadu_pd(squared + k), l)));
#endif
  for (; k < size; ++k) marks.set(k, static_cast<int>(!(squared[k] > limit)));
}

// Marks every index in [from, size).
inline void markAll(int from, int size, IndexMarks& marks) {
  for (int k = from; k < size; ++k) marks.set(k);
}

}  // namespace lookout::planner
