// Texture objects, images and parameters, and the texture environment (GL ES 1.1 section 3.7).
// Images are kept as RGBA8 texels of level 0 (a LUMINANCE texel L as (L, L, L, 1), ALPHA A as
// (1, 1, 1, A)); the environment is mapped per base format to the rasterizer's REPLACE, MODULATE,
// DECAL, ADD or BLEND so that the result is GL's (vertex_pipeline.cpp). Mipmap levels above 0 are
// accepted and not sampled: a mipmapped minification filter samples level 0 with the magnification
// filter once the texture is complete (every level given, or GL_GENERATE_MIPMAP). The GL_COMBINE
// environment and compressed textures are GL_INVALID_ENUM here.
#include <algorithm>
#include <cstring>

#include "context.hpp"

namespace gazelight::gles1 {
namespace {

bool power_of_two(GLsizei v) {
  return v > 0 && (v & (v - 1)) == 0;
}

bool valid_format(GLenum f) {
  return f == GL_RGBA || f == GL_RGB || f == GL_LUMINANCE || f == GL_LUMINANCE_ALPHA || f == GL_ALPHA;
}

/// Bytes per texel of `format` and `type`, or 0 when the pair is not a GL ES 1.1 one.
int texel_bytes(GLenum format, GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return format == GL_RGBA ? 4 : format == GL_RGB ? 3 : format == GL_LUMINANCE_ALPHA ? 2 : 1;
    case GL_UNSIGNED_SHORT_5_6_5:
      return format == GL_RGB ? 2 : 0;
    case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_5_5_5_1:
      return format == GL_RGBA ? 2 : 0;
    default:
      return 0;
  }
}

uint8_t expand(uint32_t value, int bits) {
  const uint32_t max = (1u << bits) - 1;
  return static_cast<uint8_t>((value * 255 + max / 2) / max);
}

raster::Rgba8 decode_texel(const uint8_t* p, GLenum format, GLenum type) {
  if (type == GL_UNSIGNED_SHORT_5_6_5 || type == GL_UNSIGNED_SHORT_4_4_4_4 ||
      type == GL_UNSIGNED_SHORT_5_5_5_1) {
    uint16_t v = 0;
    std::memcpy(&v, p, 2);
    if (type == GL_UNSIGNED_SHORT_5_6_5)
      return {expand(v >> 11, 5), expand((v >> 5) & 63, 6), expand(v & 31, 5), 255};
    if (type == GL_UNSIGNED_SHORT_4_4_4_4) {
      return {expand(v >> 12, 4), expand((v >> 8) & 15, 4), expand((v >> 4) & 15, 4), expand(v & 15, 4)};
    }
    return {expand(v >> 11, 5), expand((v >> 6) & 31, 5), expand((v >> 1) & 31, 5),
            static_cast<uint8_t>((v & 1) * 255)};
  }
  switch (format) {
    case GL_RGBA:
      return {p[0], p[1], p[2], p[3]};
    case GL_RGB:
      return {p[0], p[1], p[2], 255};
    case GL_LUMINANCE:
      return {p[0], p[0], p[0], 255};
    case GL_LUMINANCE_ALPHA:
      return {p[0], p[0], p[0], p[1]};
    default:  // GL_ALPHA
      return {255, 255, 255, p[0]};
  }
}

/// Copies a width × height client image into `texels` at (x0, y0) of a texture `texture_width` wide.
void unpack(const Context& c, const void* pixels, GLenum format, GLenum type, int x0, int y0, int width,
            int height, int texture_width, std::vector<raster::Rgba8>& texels) {
  const int bytes = texel_bytes(format, type);
  const size_t alignment = static_cast<size_t>(c.unpack_alignment);
  const size_t row_bytes = (static_cast<size_t>(width) * bytes + alignment - 1) / alignment * alignment;
  const auto* in = static_cast<const uint8_t*>(pixels);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      texels[static_cast<size_t>(y0 + y) * texture_width + (x0 + x)] =
          decode_texel(in + y * row_bytes + static_cast<size_t>(x) * bytes, format, type);
    }
  }
}

bool valid_filter(GLenum f, bool minification) {
  if (f == GL_NEAREST || f == GL_LINEAR) return true;
  return minification && (f == GL_NEAREST_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_NEAREST ||
                          f == GL_NEAREST_MIPMAP_LINEAR || f == GL_LINEAR_MIPMAP_LINEAR);
}

bool texture_target(Context& c, GLenum target) {
  if (target == GL_TEXTURE_2D) return true;
  set_error(c, GL_INVALID_ENUM);
  return false;
}

}  // namespace
}  // namespace gazelight::gles1

namespace raster = gazelight::raster;
using gazelight::gles1::Context;
using gazelight::gles1::current;
using gazelight::gles1::set_error;
using gazelight::gles1::TextureObject;

// NOLINTBEGIN(readability-identifier-naming)
extern "C" {

GL_API void GL_APIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  Context* c = current();
  if (c == nullptr) return;
  if (n < 0) return set_error(*c, GL_INVALID_VALUE);
  if (textures == nullptr) return;
  for (GLsizei i = 0; i < n; ++i) {
    while (c->textures.count(c->next_texture_name) != 0 ||
           c->reserved_textures.count(c->next_texture_name) != 0) {
      ++c->next_texture_name;
    }
    textures[i] = c->next_texture_name;
    c->reserved_textures.insert(c->next_texture_name++);
  }
}

GL_API void GL_APIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  Context* c = current();
  if (c == nullptr) return;
  if (n < 0) return set_error(*c, GL_INVALID_VALUE);
  if (textures == nullptr) return;
  for (GLsizei i = 0; i < n; ++i) {
    if (textures[i] == 0) continue;
    c->textures.erase(textures[i]);
    c->reserved_textures.erase(textures[i]);
    if (c->bound_texture == textures[i]) c->bound_texture = 0;
  }
}

GL_API void GL_APIENTRY glBindTexture(GLenum target, GLuint texture) {
  Context* c = current();
  if (c == nullptr || !gazelight::gles1::texture_target(*c, target)) return;
  c->textures[texture];  // a new name becomes a texture object when first bound
  c->reserved_textures.erase(texture);
  c->bound_texture = texture;
}

GL_API GLboolean GL_APIENTRY glIsTexture(GLuint texture) {
  Context* c = current();
  return c != nullptr && texture != 0 && c->textures.count(texture) != 0 ? GL_TRUE : GL_FALSE;
}

GL_API void GL_APIENTRY glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width,
                                     GLsizei height, GLint border, GLenum format, GLenum type,
                                     const void* pixels) {
  Context* c = current();
  if (c == nullptr || !gazelight::gles1::texture_target(*c, target)) return;
  if (!gazelight::gles1::valid_format(format) ||
      (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT_5_6_5 && type != GL_UNSIGNED_SHORT_4_4_4_4 &&
       type != GL_UNSIGNED_SHORT_5_5_5_1)) {
    return set_error(*c, GL_INVALID_ENUM);
  }
  if (level < 0 || width < 0 || height < 0 || width > gazelight::gles1::kMaxTextureSize ||
      height > gazelight::gles1::kMaxTextureSize || border != 0 ||
      (width > 0 && !gazelight::gles1::power_of_two(width)) ||
      (height > 0 && !gazelight::gles1::power_of_two(height))) {
    return set_error(*c, GL_INVALID_VALUE);
  }
  if (static_cast<GLenum>(internalformat) != format) return set_error(*c, GL_INVALID_OPERATION);
  if (gazelight::gles1::texel_bytes(format, type) == 0) return set_error(*c, GL_INVALID_OPERATION);
  if (level > 0) {
    // Kept only as far as completeness goes: levels above 0 are not sampled.
    TextureObject& t = c->bound();
    const bool consistent = level < 31 && t.format == format &&
                            width == std::max(1, t.image.width() >> level) &&
                            height == std::max(1, t.image.height() >> level);
    if (consistent) {
      t.levels_given |= 1u << level;
    } else if (level < 31) {
      t.levels_given &= ~(1u << level);
    }
    return;
  }
  std::vector<gazelight::raster::Rgba8> texels(static_cast<size_t>(width) * height,
                                               gazelight::raster::Rgba8{0, 0, 0, 255});
  if (pixels != nullptr)
    gazelight::gles1::unpack(*c, pixels, format, type, 0, 0, width, height, width, texels);
  TextureObject& t = c->bound();
  t.image = gazelight::raster::Texture(width, height, std::move(texels));
  t.format = format;
  t.levels_given = 1u;  // a new level 0: the other levels must match it again
}

GL_API void GL_APIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                        GLsizei width, GLsizei height, GLenum format, GLenum type,
                                        const void* pixels) {
  Context* c = current();
  if (c == nullptr || !gazelight::gles1::texture_target(*c, target)) return;
  if (!gazelight::gles1::valid_format(format) || gazelight::gles1::texel_bytes(format, type) == 0) {
    return set_error(*c, GL_INVALID_ENUM);
  }
  TextureObject& t = c->bound();
  if (level < 0 || width < 0 || height < 0 || xoffset < 0 || yoffset < 0)
    return set_error(*c, GL_INVALID_VALUE);
  if (level > 0) return;
  if (t.format == 0) return set_error(*c, GL_INVALID_OPERATION);
  if (xoffset + width > t.image.width() || yoffset + height > t.image.height()) {
    return set_error(*c, GL_INVALID_VALUE);
  }
  if (format != t.format) return set_error(*c, GL_INVALID_OPERATION);
  if (pixels == nullptr || width == 0 || height == 0) return;
  std::vector<gazelight::raster::Rgba8> texels(t.image.texels_for_update().begin(),
                                               t.image.texels_for_update().end());
  gazelight::gles1::unpack(*c, pixels, format, type, xoffset, yoffset, width, height, t.image.width(),
                           texels);
  std::copy(texels.begin(), texels.end(), t.image.texels_for_update().begin());
}

GL_API void GL_APIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                                         GLsizei width, GLsizei height, GLint border) {
  Context* c = current();
  if (c == nullptr || !gazelight::gles1::texture_target(*c, target)) return;
  if (!gazelight::gles1::valid_format(internalformat)) return set_error(*c, GL_INVALID_ENUM);
  if (level < 0 || width < 0 || height < 0 || border != 0 || width > gazelight::gles1::kMaxTextureSize ||
      height > gazelight::gles1::kMaxTextureSize || (width > 0 && !gazelight::gles1::power_of_two(width)) ||
      (height > 0 && !gazelight::gles1::power_of_two(height))) {
    return set_error(*c, GL_INVALID_VALUE);
  }
  if (level > 0 || c->draw == nullptr) return;
  std::vector<uint8_t> rgba(static_cast<size_t>(width) * height * 4, 0);
  const GLint pack = c->pack_alignment;
  c->pack_alignment = 4;
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  c->pack_alignment = pack;
  std::vector<gazelight::raster::Rgba8> texels(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < texels.size(); ++i) {
    const uint8_t* p = &rgba[i * 4];
    gazelight::raster::Rgba8 t{p[0], p[1], p[2], p[3]};
    if (internalformat == GL_RGB) t.a = 255;
    if (internalformat == GL_LUMINANCE) t = {p[0], p[0], p[0], 255};
    if (internalformat == GL_LUMINANCE_ALPHA) t = {p[0], p[0], p[0], p[3]};
    if (internalformat == GL_ALPHA) t = {255, 255, 255, p[3]};
    texels[i] = t;
  }
  TextureObject& t = c->bound();
  t.image = gazelight::raster::Texture(width, height, std::move(texels));
  t.format = internalformat;
}

GL_API void GL_APIENTRY glCopyTexSubImage2D(GLenum target, GLint /*level*/, GLint /*xoffset*/,
                                            GLint /*yoffset*/, GLint /*x*/, GLint /*y*/, GLsizei /*width*/,
                                            GLsizei /*height*/) {
  Context* c = current();
  if (c == nullptr || !gazelight::gles1::texture_target(*c, target)) return;
  set_error(*c, GL_INVALID_OPERATION);
}

GL_API void GL_APIENTRY glCompressedTexImage2D(GLenum target, GLint /*level*/, GLenum /*internalformat*/,
                                               GLsizei /*width*/, GLsizei /*height*/, GLint /*border*/,
                                               GLsizei /*imageSize*/, const void* /*data*/) {
  Context* c = current();
  if (c == nullptr || !gazelight::gles1::texture_target(*c, target)) return;
  set_error(*c, GL_INVALID_ENUM);  // no compressed formats (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0)
}

GL_API void GL_APIENTRY glCompressedTexSubImage2D(GLenum target, GLint /*level*/, GLint /*xoffset*/,
                                                  GLint /*yoffset*/, GLsizei /*width*/, GLsizei /*height*/,
                                                  GLenum /*format*/, GLsizei /*imageSize*/,
                                                  const void* /*data*/) {
  Context* c = current();
  if (c == nullptr || !gazelight::gles1::texture_target(*c, target)) return;
  set_error(*c, GL_INVALID_ENUM);
}

GL_API void GL_APIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  Context* c = current();
  if (c == nullptr || !gazelight::gles1::texture_target(*c, target)) return;
  TextureObject& t = c->bound();
  const auto value = static_cast<GLenum>(param);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (!gazelight::gles1::valid_filter(value, true)) return set_error(*c, GL_INVALID_ENUM);
      t.min_filter = value;
      return;
    case GL_TEXTURE_MAG_FILTER:
      if (!gazelight::gles1::valid_filter(value, false)) return set_error(*c, GL_INVALID_ENUM);
      t.mag_filter = value;
      return;
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
      if (value != GL_REPEAT && value != GL_CLAMP_TO_EDGE) return set_error(*c, GL_INVALID_ENUM);
      (pname == GL_TEXTURE_WRAP_S ? t.wrap_s : t.wrap_t) = value;
      return;
    case GL_GENERATE_MIPMAP:
      t.generate_mipmap = param != 0;
      return;
    default:
      set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  glTexParameteri(target, pname, static_cast<GLint>(param));
}

GL_API void GL_APIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  if (params != nullptr) glTexParameteri(target, pname, params[0]);
}

GL_API void GL_APIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (params != nullptr) glTexParameteri(target, pname, static_cast<GLint>(params[0]));
}

GL_API void GL_APIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr || !gazelight::gles1::texture_target(*c, target)) return;
  const TextureObject& t = c->bound();
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      params[0] = static_cast<GLint>(t.min_filter);
      return;
    case GL_TEXTURE_MAG_FILTER:
      params[0] = static_cast<GLint>(t.mag_filter);
      return;
    case GL_TEXTURE_WRAP_S:
      params[0] = static_cast<GLint>(t.wrap_s);
      return;
    case GL_TEXTURE_WRAP_T:
      params[0] = static_cast<GLint>(t.wrap_t);
      return;
    case GL_GENERATE_MIPMAP:
      params[0] = t.generate_mipmap ? 1 : 0;
      return;
    default:
      set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  GLint value = 0;
  Context* c = current();
  const GLenum before = c != nullptr ? c->error : GL_NO_ERROR;
  glGetTexParameteriv(target, pname, &value);
  if (params != nullptr && c != nullptr && (c->error == before)) params[0] = static_cast<GLfloat>(value);
}

GL_API void GL_APIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  Context* c = current();
  if (c == nullptr) return;
  if (target == GL_POINT_SPRITE_OES) return;  // no point sprites: nothing to replace
  if (target != GL_TEXTURE_ENV) return set_error(*c, GL_INVALID_ENUM);
  if (pname != GL_TEXTURE_ENV_MODE) return set_error(*c, GL_INVALID_ENUM);
  const auto mode = static_cast<GLenum>(param);
  if (mode != GL_REPLACE && mode != GL_MODULATE && mode != GL_DECAL && mode != GL_ADD && mode != GL_BLEND) {
    return set_error(*c, GL_INVALID_ENUM);
  }
  c->tex_env_mode = mode;
}

GL_API void GL_APIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  glTexEnvi(target, pname, static_cast<GLint>(param));
}

GL_API void GL_APIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  if (target == GL_TEXTURE_ENV && pname == GL_TEXTURE_ENV_COLOR) {
    c->tex_env_color = glm::vec4(params[0], params[1], params[2], params[3]) / 2147483647.0f;
    return;
  }
  glTexEnvi(target, pname, params[0]);
}

GL_API void GL_APIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  if (target == GL_TEXTURE_ENV && pname == GL_TEXTURE_ENV_COLOR) {
    c->tex_env_color = glm::vec4(params[0], params[1], params[2], params[3]);
    return;
  }
  glTexEnvi(target, pname, static_cast<GLint>(params[0]));
}

GL_API void GL_APIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  if (target == GL_TEXTURE_ENV && pname == GL_TEXTURE_ENV_COLOR) {
    // Colours map [0, 1] onto the integer range, as glGetIntegerv does.
    for (int i = 0; i < 4; ++i) {
      params[i] =
          static_cast<GLint>(std::clamp(static_cast<double>(c->tex_env_color[i]), 0.0, 1.0) * 2147483647.0);
    }
    return;
  }
  if (target != GL_TEXTURE_ENV || pname != GL_TEXTURE_ENV_MODE) return set_error(*c, GL_INVALID_ENUM);
  params[0] = static_cast<GLint>(c->tex_env_mode);
}

GL_API void GL_APIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  if (target == GL_TEXTURE_ENV && pname == GL_TEXTURE_ENV_COLOR) {
    for (int i = 0; i < 4; ++i) params[i] = c->tex_env_color[i];
    return;
  }
  if (target != GL_TEXTURE_ENV || pname != GL_TEXTURE_ENV_MODE) return set_error(*c, GL_INVALID_ENUM);
  params[0] = static_cast<GLfloat>(c->tex_env_mode);
}

GL_API void GL_APIENTRY glActiveTexture(GLenum texture) {
  Context* c = current();
  if (c == nullptr) return;
  if (texture != GL_TEXTURE0) set_error(*c, GL_INVALID_ENUM);  // one texture unit
}

GL_API void GL_APIENTRY glClientActiveTexture(GLenum texture) {
  Context* c = current();
  if (c == nullptr) return;
  if (texture != GL_TEXTURE0) set_error(*c, GL_INVALID_ENUM);
}

}  // extern "C"
// NOLINTEND(readability-identifier-naming)
