#include "fragment.hpp"

#include <algorithm>

namespace gazelight::raster::detail {

Rgba8 apply_tex_env(TexEnv mode, Rgba8 fragment, Rgba8 texel, Rgba8 env_color) {
  switch (mode) {
    case TexEnv::kReplace:
      return texel;
    case TexEnv::kModulate:
      return {multiply_unorm8(fragment.r, texel.r), multiply_unorm8(fragment.g, texel.g),
              multiply_unorm8(fragment.b, texel.b), multiply_unorm8(fragment.a, texel.a)};
    case TexEnv::kDecal: {
      const uint32_t keep = 255u - texel.a;
      return {divide_by_255(fragment.r * keep + texel.r * texel.a),
              divide_by_255(fragment.g * keep + texel.g * texel.a),
              divide_by_255(fragment.b * keep + texel.b * texel.a), fragment.a};
    }
    case TexEnv::kAdd: {
      auto add = [](uint8_t a, uint8_t b) { return static_cast<uint8_t>(std::min(255, a + b)); };
      return {add(fragment.r, texel.r), add(fragment.g, texel.g), add(fragment.b, texel.b),
              multiply_unorm8(fragment.a, texel.a)};
    }
    case TexEnv::kBlend: {
      auto mix = [](uint32_t f, uint32_t t, uint32_t c) { return divide_by_255(f * (255u - t) + c * t); };
      return {mix(fragment.r, texel.r, env_color.r), mix(fragment.g, texel.g, env_color.g),
              mix(fragment.b, texel.b, env_color.b), multiply_unorm8(fragment.a, texel.a)};
    }
  }
  return fragment;
}

Rgba8 add_secondary(Rgba8 color, Rgba8 secondary) {
  auto add = [](uint8_t a, uint8_t b) { return static_cast<uint8_t>(std::min(255, a + b)); };
  return {add(color.r, secondary.r), add(color.g, secondary.g), add(color.b, secondary.b), color.a};
}

Rgba8 blend(BlendMode mode, Rgba8 source, Rgba8 destination) {
  switch (mode) {
    case BlendMode::kOff:
      return source;
    case BlendMode::kAlpha: {
      const uint32_t a = source.a;
      const uint32_t keep = 255u - a;
      return {divide_by_255(source.r * a + destination.r * keep),
              divide_by_255(source.g * a + destination.g * keep),
              divide_by_255(source.b * a + destination.b * keep),
              divide_by_255(source.a * a + destination.a * keep)};
    }
    case BlendMode::kAdditive: {
      auto add = [](uint8_t s, uint8_t d) { return static_cast<uint8_t>(std::min(255, s + d)); };
      return {add(source.r, destination.r), add(source.g, destination.g), add(source.b, destination.b),
              add(source.a, destination.a)};
    }
    case BlendMode::kFactors:
      break;  // the factors are not part of the mode
  }
  return source;
}

namespace {

/// A blend factor's four channels in [0, 255].
Rgba8 factor_channels(BlendFactor factor, Rgba8 s, Rgba8 d) {
  auto inverse = [](Rgba8 c) {
    return Rgba8{static_cast<uint8_t>(255 - c.r), static_cast<uint8_t>(255 - c.g),
                 static_cast<uint8_t>(255 - c.b), static_cast<uint8_t>(255 - c.a)};
  };
  auto all = [](uint8_t v) { return Rgba8{v, v, v, v}; };
  switch (factor) {
    case BlendFactor::kZero:
      return all(0);
    case BlendFactor::kOne:
      return all(255);
    case BlendFactor::kSrcColor:
      return s;
    case BlendFactor::kOneMinusSrcColor:
      return inverse(s);
    case BlendFactor::kDstColor:
      return d;
    case BlendFactor::kOneMinusDstColor:
      return inverse(d);
    case BlendFactor::kSrcAlpha:
      return all(s.a);
    case BlendFactor::kOneMinusSrcAlpha:
      return all(static_cast<uint8_t>(255 - s.a));
    case BlendFactor::kDstAlpha:
      return all(d.a);
    case BlendFactor::kOneMinusDstAlpha:
      return all(static_cast<uint8_t>(255 - d.a));
    case BlendFactor::kSrcAlphaSaturate: {
      const auto f = static_cast<uint8_t>(std::min(s.a, static_cast<uint8_t>(255 - d.a)));
      return {f, f, f, 255};
    }
  }
  return all(0);
}

}  // namespace

Rgba8 blend_factors(BlendFactor source_factor, BlendFactor destination_factor, Rgba8 source,
                    Rgba8 destination) {
  const Rgba8 fs = factor_channels(source_factor, source, destination);
  const Rgba8 fd = factor_channels(destination_factor, source, destination);
  // round(x / 255) by integer division: x / 255 is never an odd multiple of 1/2.
  auto channel = [](uint32_t s, uint32_t f_s, uint32_t d, uint32_t f_d) {
    return static_cast<uint8_t>(std::min(255u, (s * f_s + d * f_d + 127u) / 255u));
  };
  return {channel(source.r, fs.r, destination.r, fd.r), channel(source.g, fs.g, destination.g, fd.g),
          channel(source.b, fs.b, destination.b, fd.b), channel(source.a, fs.a, destination.a, fd.a)};
}

Rgba8 apply_fog(Rgba8 color, uint8_t f, Rgba8 fog) {
  const uint32_t keep = 255u - f;
  return {divide_by_255(color.r * f + fog.r * keep), divide_by_255(color.g * f + fog.g * keep),
          divide_by_255(color.b * f + fog.b * keep), color.a};
}

namespace {

uint8_t logic_op_byte(LogicOp op, uint8_t s, uint8_t d) {
  auto byte = [](unsigned v) { return static_cast<uint8_t>(v & 0xFFu); };
  switch (op) {
    case LogicOp::kClear:
      return 0;
    case LogicOp::kAnd:
      return byte(s & d);
    case LogicOp::kAndReverse:
      return byte(s & ~d);
    case LogicOp::kCopy:
      return s;
    case LogicOp::kAndInverted:
      return byte(~s & d);
    case LogicOp::kNoop:
      return d;
    case LogicOp::kXor:
      return byte(s ^ d);
    case LogicOp::kOr:
      return byte(s | d);
    case LogicOp::kNor:
      return byte(~(s | d));
    case LogicOp::kEquiv:
      return byte(~(s ^ d));
    case LogicOp::kInvert:
      return byte(~d);
    case LogicOp::kOrReverse:
      return byte(s | ~d);
    case LogicOp::kCopyInverted:
      return byte(~s);
    case LogicOp::kOrInverted:
      return byte(~s | d);
    case LogicOp::kNand:
      return byte(~(s & d));
    case LogicOp::kSet:
      return 0xFF;
  }
  return s;
}

}  // namespace

Rgba8 apply_logic_op(LogicOp op, PixelFormat format, Rgba8 source, const uint8_t* stored_bytes) {
  // On the stored bytes: for RGB565 that is the 5-6-5 bits, as GL's logic op specifies.
  uint8_t bytes[4] = {};
  store_pixel(format, bytes, source);
  for (int i = 0; i < bytes_per_pixel(format); ++i) bytes[i] = logic_op_byte(op, bytes[i], stored_bytes[i]);
  return load_pixel(format, bytes);
}

Rgba8 apply_color_write_mask(uint8_t write_mask, Rgba8 result, Rgba8 stored) {
  return {(write_mask & kWriteRed) != 0 ? result.r : stored.r,
          (write_mask & kWriteGreen) != 0 ? result.g : stored.g,
          (write_mask & kWriteBlue) != 0 ? result.b : stored.b,
          (write_mask & kWriteAlpha) != 0 ? result.a : stored.a};
}

}  // namespace gazelight::raster::detail
