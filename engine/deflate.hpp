// A fast zlib-stream (RFC 1950/1951) encoder for filtered PNG image data:
// LZ77 matches of whole pixels only, found through one hash probe a pixel,
// then dynamic Huffman blocks. zlib's deflate at level 1 looks for matches at
// every byte; rendered frames repeat whole pixels (flat areas, the row above),
// so searching pixel by pixel finds nearly the same matches in a third of
// the probes (docs/performance.md has the figures).
#pragma once

#include <cstddef>
#include <vector>

namespace knot {

// The zlib stream of `rows` rows of `row_bytes` bytes at `data`: each row a
// PNG filter byte, then pixels of `pixel_bytes` bytes (row_bytes - 1 must be
// a multiple of it), appended to `out` (a PNG's IDAT chunk). Throws
// std::invalid_argument when the sizes do not fit that shape.
void deflate_rows(const unsigned char* data, std::size_t rows, std::size_t row_bytes,
                  std::size_t pixel_bytes, std::vector<unsigned char>& out);

} // namespace knot
