#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace povbench {

// An integer array from a numpy .npy file, values in C (row-major) order.
struct NpyArray {
  std::vector<size_t> shape;
  std::vector<int64_t> values;
};

// Reads version 1 to 3 files of little-endian integers (`descr` <i1 to <i8,
// <u1 to <u8) in C order; anything else is an InputError naming the file
// and what is unsupported.
NpyArray ReadNpy(const std::string& file);
NpyArray ParseNpy(std::string_view bytes, const std::string& file);

}  // namespace povbench
