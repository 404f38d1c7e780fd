// Per-tile lists of triangle references, in submission order, in fixed-size chunks taken from a
// pool laid out before the frame.
#pragma once

#include <cstdint>

namespace spectrast::raster {

inline constexpr uint32_t kNoChunk = 0xffffffffu;
inline constexpr int kBinChunkEntries = 30;  // 30 + 2 words: a 128-byte chunk

struct BinChunk {
  uint32_t next;
  uint32_t count;
  uint32_t setup[kBinChunkEntries];
};

struct TileBin {
  uint32_t head;
  uint32_t tail;
};

class BinPool {
 public:
  void attach(TileBin* bins, uint32_t tile_count, BinChunk* chunks, uint32_t chunk_count) {
    bins_ = bins;
    tile_count_ = tile_count;
    chunks_ = chunks;
    chunk_count_ = chunk_count;
  }

  void clear() {
    for (uint32_t t = 0; t < tile_count_; ++t) bins_[t] = {kNoChunk, kNoChunk};
    used_ = 0;
  }

  // Chunks that appending one reference to `tile` would take (0 or 1).
  uint32_t chunks_needed(uint32_t tile) const {
    const uint32_t tail = bins_[tile].tail;
    return tail == kNoChunk || chunks_[tail].count == kBinChunkEntries ? 1 : 0;
  }
  uint32_t chunks_free() const { return chunk_count_ - used_; }
  uint32_t chunks_used() const { return used_; }

  // Callers check chunks_needed against chunks_free first, so this cannot fail.
  void append(uint32_t tile, uint32_t setup_index) {
    TileBin& bin = bins_[tile];
    if (chunks_needed(tile) != 0) {
      const uint32_t fresh = used_++;
      chunks_[fresh].next = kNoChunk;
      chunks_[fresh].count = 0;
      if (bin.tail == kNoChunk) {
        bin.head = fresh;
      } else {
        chunks_[bin.tail].next = fresh;
      }
      bin.tail = fresh;
    }
    BinChunk& chunk = chunks_[bin.tail];
    chunk.setup[chunk.count++] = setup_index;
  }

  // Forgets what was appended since chunks_used() was `chunks` and the next setup `first_setup`:
  // each bin's chunks are in allocation order and its references in setup order, so its old
  // tail is its last chunk below `chunks`, cut after its last reference below `first_setup`.
  void rewind(uint32_t chunks, uint32_t first_setup) {
    for (uint32_t t = 0; t < tile_count_; ++t) {
      TileBin& bin = bins_[t];
      if (bin.head == kNoChunk) continue;
      if (bin.head >= chunks) {
        bin = {kNoChunk, kNoChunk};
        continue;
      }
      uint32_t c = bin.head;
      while (chunks_[c].next != kNoChunk && chunks_[c].next < chunks) c = chunks_[c].next;
      chunks_[c].next = kNoChunk;
      while (chunks_[c].count > 0 && chunks_[c].setup[chunks_[c].count - 1] >= first_setup)
        --chunks_[c].count;
      bin.tail = c;
    }
    used_ = chunks;
  }

  uint32_t head(uint32_t tile) const { return bins_[tile].head; }
  const BinChunk& chunk(uint32_t index) const { return chunks_[index]; }

 private:
  TileBin* bins_ = nullptr;
  uint32_t tile_count_ = 0;
  BinChunk* chunks_ = nullptr;
  uint32_t chunk_count_ = 0;
  uint32_t used_ = 0;
};

}  // namespace spectrast::raster
