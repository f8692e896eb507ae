// Little-endian field access for USB report layouts (private to the decoders).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace gazelight::hmd::tracking {

inline std::uint16_t get_u16_le(std::span<const std::uint8_t> bytes, std::size_t at) {
  return static_cast<std::uint16_t>(bytes[at] | (bytes[at + 1] << 8U));
}

inline std::int16_t get_i16_le(std::span<const std::uint8_t> bytes, std::size_t at) {
  return static_cast<std::int16_t>(get_u16_le(bytes, at));
}

inline std::uint32_t get_u32_le(std::span<const std::uint8_t> bytes, std::size_t at) {
  return get_u16_le(bytes, at) | (static_cast<std::uint32_t>(get_u16_le(bytes, at + 2)) << 16U);
}

inline void put_u16_le(std::span<std::uint8_t> bytes, std::size_t at, std::uint16_t value) {
  bytes[at] = static_cast<std::uint8_t>(value & 0xFFU);
  bytes[at + 1] = static_cast<std::uint8_t>(value >> 8U);
}

inline void put_i16_le(std::span<std::uint8_t> bytes, std::size_t at, std::int16_t value) {
  put_u16_le(bytes, at, static_cast<std::uint16_t>(value));
}

inline void put_u32_le(std::span<std::uint8_t> bytes, std::size_t at, std::uint32_t value) {
  put_u16_le(bytes, at, static_cast<std::uint16_t>(value & 0xFFFFU));
  put_u16_le(bytes, at + 2, static_cast<std::uint16_t>(value >> 16U));
}

}  // namespace gazelight::hmd::tracking
