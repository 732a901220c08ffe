#pragma once
// The libFuzzer target bodies: each takes the fuzz input, returns 0, and either accepts
// it or sees the documented exception; anything else is a finding (fuzz_support.h).
#include <cstddef>
#include <cstdint>

namespace whet::fuzz {
int run_obj(const std::uint8_t* data, std::size_t size);
int run_off(const std::uint8_t* data, std::size_t size);
int run_ply(const std::uint8_t* data, std::size_t size);
int run_stl(const std::uint8_t* data, std::size_t size);
int run_scene(const std::uint8_t* data, std::size_t size);
int run_batch(const std::uint8_t* data, std::size_t size);
int run_volume(const std::uint8_t* data, std::size_t size);
int run_recover(const std::uint8_t* data, std::size_t size);
}  // namespace whet::fuzz
