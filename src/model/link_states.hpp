#pragma once
// LinkStates: the LinkState of every link, stored in blocks of linkBlockSize links where
// each of the 16 words of a state (LinkWord) is a run of linkBlockSize doubles, one per
// link (an array of structures of arrays), and `broken` is one bit per link. A SIMD
// kernel then loads a word of 4 or 8 consecutive links with one aligned instruction and no
// transpose, and a link costs 128 bytes and one bit instead of sizeof(LinkState) = 136.
// The layout is lossless: get(k) returns the bits set(k) stored. Data only.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/pair_state.hpp"

namespace demcrete {

inline constexpr std::size_t linkBlockSize = 8;

// the words of a LinkState, in block order
enum LinkWord : int {
  wordDEq,
  wordDMin,
  wordDRef,
  wordUnloadRatio,
  wordMaxOpening,
  wordPeakOpening,
  wordShearX,
  wordShearY,
  wordShearZ,
  wordBendingX,
  wordBendingY,
  wordBendingZ,
  wordTwisting,
  wordNormalX,
  wordNormalY,
  wordNormalZ,
  linkWordCount
};

struct alignas(64) LinkStateBlock {
  double word[linkWordCount][linkBlockSize];
};

class LinkStates {
 public:
  std::size_t size() const { return size_; }

  // n states; new ones are LinkState{} (not broken), and so is what a shrink leaves behind
  // in the last block
  void resize(std::size_t n) {
    const std::size_t old = size_;
    blocks_.resize((n + linkBlockSize - 1) / linkBlockSize);
    broken_.resize(blocks_.size(), 0);
    size_ = n;
    for (std::size_t k = std::min(old, n); k < blocks_.size() * linkBlockSize; ++k)
      set(k, LinkState{});
  }
  void reserve(std::size_t n) {
    blocks_.reserve((n + linkBlockSize - 1) / linkBlockSize);
    broken_.reserve(blocks_.capacity());
  }

  LinkState get(std::size_t k) const {
    const LinkStateBlock& b = blocks_[k / linkBlockSize];
    const std::size_t l = k % linkBlockSize;
    auto w = [&](LinkWord i) { return b.word[i][l]; };
    LinkState s;
    s.normal = {w(wordDEq),         w(wordDMin),       w(wordDRef),
                w(wordUnloadRatio), w(wordMaxOpening), w(wordPeakOpening)};
    s.tangential.shear = {w(wordShearX), w(wordShearY), w(wordShearZ)};
    s.tangential.bending = {w(wordBendingX), w(wordBendingY), w(wordBendingZ)};
    s.tangential.twisting = w(wordTwisting);
    s.tangential.normal = {w(wordNormalX), w(wordNormalY), w(wordNormalZ)};
    s.broken = broken(k);
    return s;
  }

  void set(std::size_t k, const LinkState& s) {
    LinkStateBlock& b = blocks_[k / linkBlockSize];
    const std::size_t l = k % linkBlockSize;
    auto w = [&](LinkWord i, double v) { b.word[i][l] = v; };
    w(wordDEq, s.normal.dEq);
    w(wordDMin, s.normal.dMin);
    w(wordDRef, s.normal.dRef);
    w(wordUnloadRatio, s.normal.unloadRatio);
    w(wordMaxOpening, s.normal.maxOpening);
    w(wordPeakOpening, s.normal.peakOpening);
    w(wordShearX, s.tangential.shear.x);
    w(wordShearY, s.tangential.shear.y);
    w(wordShearZ, s.tangential.shear.z);
    w(wordBendingX, s.tangential.bending.x);
    w(wordBendingY, s.tangential.bending.y);
    w(wordBendingZ, s.tangential.bending.z);
    w(wordTwisting, s.tangential.twisting);
    w(wordNormalX, s.tangential.normal.x);
    w(wordNormalY, s.tangential.normal.y);
    w(wordNormalZ, s.tangential.normal.z);
    const auto bit = std::uint8_t(1u << l);
    std::uint8_t& bits = broken_[k / linkBlockSize];
    bits = s.broken ? std::uint8_t(bits | bit) : std::uint8_t(bits & ~bit);
  }

  void push_back(const LinkState& s) {
    resize(size_ + 1);
    set(size_ - 1, s);
  }

  bool broken(std::size_t k) const {
    return (broken_[k / linkBlockSize] >> (k % linkBlockSize)) & 1u;
  }

  // the blocks, and one byte per block holding the `broken` bit of link l at bit l
  LinkStateBlock* blocks() { return blocks_.data(); }
  const LinkStateBlock* blocks() const { return blocks_.data(); }
  const std::uint8_t* brokenBits() const { return broken_.data(); }

 private:
  std::vector<LinkStateBlock> blocks_;
  std::vector<std::uint8_t> broken_;
  std::size_t size_ = 0;
};

}  // namespace demcrete
