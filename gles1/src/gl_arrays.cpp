// Vertex arrays, buffer objects and the draw calls (GL ES 1.1 sections 2.8, 2.9): pointers are
// checked when given, indices when drawn (an index beyond what an array holds in its buffer object
// is GL_INVALID_OPERATION here rather than a read out of bounds).
#include <algorithm>
#include <cstring>
#include <vector>

#include "context.hpp"
#include "vertex_pipeline.hpp"

namespace gazelight::gles1 {
namespace {

void set_pointer(Context& c, ArrayPointer& array, GLint size, GLenum type, GLsizei stride,
                 const void* pointer, std::initializer_list<GLint> sizes,
                 std::initializer_list<GLenum> types) {
  if (std::find(sizes.begin(), sizes.end(), size) == sizes.end() || stride < 0) {
    return set_error(c, GL_INVALID_VALUE);
  }
  if (std::find(types.begin(), types.end(), type) == types.end()) return set_error(c, GL_INVALID_ENUM);
  array.size = size;
  array.type = type;
  array.stride = stride;
  array.pointer = pointer;
  array.buffer = c.array_buffer;
}

ArrayPointer* client_array(Context& c, GLenum array) {
  switch (array) {
    case GL_VERTEX_ARRAY:
      return &c.vertex_array;
    case GL_NORMAL_ARRAY:
      return &c.normal_array;
    case GL_COLOR_ARRAY:
      return &c.color_array;
    case GL_TEXTURE_COORD_ARRAY:
      return &c.tex_coord_array;
    case GL_POINT_SIZE_ARRAY_OES:
      return &c.point_size_array;
    default:
      return nullptr;
  }
}

bool valid_mode(GLenum mode) {
  return mode <= GL_TRIANGLE_FAN;  // GL_POINTS (0) … GL_TRIANGLE_FAN (6)
}

/// Vertices `array` can be read for: unbounded for client memory, what its buffer holds otherwise.
uint64_t readable_vertices(const Context& c, const ArrayPointer& array) {
  if (!array.enabled || array.buffer == 0) return UINT64_MAX;
  const auto found = c.buffers.find(array.buffer);
  if (found == c.buffers.end()) return 0;
  const auto offset = reinterpret_cast<uintptr_t>(array.pointer);
  const uint64_t element = static_cast<uint64_t>(array.size) * type_bytes(array.type);
  const uint64_t stride = array.stride != 0 ? static_cast<uint64_t>(array.stride) : element;
  const uint64_t bytes = found->second.data.size();
  if (offset + element > bytes || stride == 0) return 0;
  return (bytes - offset - element) / stride + 1;
}

/// Checks the draw against the arrays, then draws.
void checked_draw(Context& c, GLenum mode, std::span<const uint32_t> indices, bool sequential) {
  if (!c.vertex_array.enabled || indices.empty()) return;  // nothing to draw (GL: no error)
  const uint32_t highest = sequential ? indices.back() : *std::max_element(indices.begin(), indices.end());
  for (const ArrayPointer* array : {&c.vertex_array, &c.normal_array, &c.color_array, &c.tex_coord_array}) {
    if (array->enabled && highest >= readable_vertices(c, *array)) return set_error(c, GL_INVALID_OPERATION);
    if (array->enabled && array->buffer == 0 && array->pointer == nullptr)
      return set_error(c, GL_INVALID_OPERATION);
  }
  draw_primitives(c, mode, indices, sequential);
}

}  // namespace

int type_bytes(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
      return 2;
    case GL_FIXED:
    case GL_FLOAT:
      return 4;
    default:
      return 0;
  }
}

ArrayReader::ArrayReader(const Context& c, const ArrayPointer& array) : type(array.type), size(array.size) {
  const int bytes = type_bytes(array.type);
  stride = array.stride != 0 ? static_cast<size_t>(array.stride) : static_cast<size_t>(array.size) * bytes;
  if (array.buffer != 0) {
    const auto found = c.buffers.find(array.buffer);
    if (found != c.buffers.end())
      base = found->second.data.data() + reinterpret_cast<uintptr_t>(array.pointer);
  } else {
    base = static_cast<const uint8_t*>(array.pointer);
  }
  if (base == nullptr) size = 0;  // nothing to read: every component takes its fallback
}

float ArrayReader::read(uint32_t i, int k, float fallback, bool normalized) const {
  if (k >= size) return fallback;
  const uint8_t* p = base + i * stride;
  switch (type) {
    case GL_FLOAT: {
      float v = 0.0f;
      std::memcpy(&v, p + static_cast<size_t>(k) * 4, 4);
      return v;
    }
    case GL_BYTE: {
      int8_t v = 0;
      std::memcpy(&v, p + k, 1);
      return normalized ? std::max(-1.0f, v / 127.0f) : static_cast<float>(v);
    }
    case GL_UNSIGNED_BYTE:
      return normalized ? p[k] / 255.0f : static_cast<float>(p[k]);
    case GL_SHORT: {
      int16_t v = 0;
      std::memcpy(&v, p + static_cast<size_t>(k) * 2, 2);
      return normalized ? std::max(-1.0f, v / 32767.0f) : static_cast<float>(v);
    }
    default: {  // GL_FIXED
      int32_t v = 0;
      std::memcpy(&v, p + static_cast<size_t>(k) * 4, 4);
      return static_cast<float>(v) / 65536.0f;
    }
  }
}

}  // namespace gazelight::gles1

namespace raster = gazelight::raster;
using gazelight::gles1::Context;
using gazelight::gles1::current;
using gazelight::gles1::set_error;

// NOLINTBEGIN(readability-identifier-naming)
extern "C" {

GL_API void GL_APIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  Context* c = current();
  if (c == nullptr) return;
  gazelight::gles1::set_pointer(*c, c->vertex_array, size, type, stride, pointer, {2, 3, 4},
                                {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT});
}

GL_API void GL_APIENTRY glNormalPointer(GLenum type, GLsizei stride, const void* pointer) {
  Context* c = current();
  if (c == nullptr) return;
  gazelight::gles1::set_pointer(*c, c->normal_array, 3, type, stride, pointer, {3},
                                {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT});
}

GL_API void GL_APIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  Context* c = current();
  if (c == nullptr) return;
  gazelight::gles1::set_pointer(*c, c->color_array, size, type, stride, pointer, {4},
                                {GL_UNSIGNED_BYTE, GL_FIXED, GL_FLOAT});
}

GL_API void GL_APIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  Context* c = current();
  if (c == nullptr) return;
  gazelight::gles1::set_pointer(*c, c->tex_coord_array, size, type, stride, pointer, {2, 3, 4},
                                {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT});
}

GL_API void GL_APIENTRY glPointSizePointerOES(GLenum type, GLsizei stride, const void* pointer) {
  Context* c = current();
  if (c == nullptr) return;
  gazelight::gles1::set_pointer(*c, c->point_size_array, 1, type, stride, pointer, {1}, {GL_FIXED, GL_FLOAT});
}

GL_API void GL_APIENTRY glEnableClientState(GLenum array) {
  Context* c = current();
  if (c == nullptr) return;
  gazelight::gles1::ArrayPointer* a = gazelight::gles1::client_array(*c, array);
  if (a == nullptr) return set_error(*c, GL_INVALID_ENUM);
  a->enabled = true;
}

GL_API void GL_APIENTRY glDisableClientState(GLenum array) {
  Context* c = current();
  if (c == nullptr) return;
  gazelight::gles1::ArrayPointer* a = gazelight::gles1::client_array(*c, array);
  if (a == nullptr) return set_error(*c, GL_INVALID_ENUM);
  a->enabled = false;
}

GL_API void GL_APIENTRY glGetPointerv(GLenum pname, void** params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  const gazelight::gles1::ArrayPointer* a = nullptr;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER:
      a = &c->vertex_array;
      break;
    case GL_NORMAL_ARRAY_POINTER:
      a = &c->normal_array;
      break;
    case GL_COLOR_ARRAY_POINTER:
      a = &c->color_array;
      break;
    case GL_TEXTURE_COORD_ARRAY_POINTER:
      a = &c->tex_coord_array;
      break;
    case GL_POINT_SIZE_ARRAY_POINTER_OES:
      a = &c->point_size_array;
      break;
    default:
      return set_error(*c, GL_INVALID_ENUM);
  }
  params[0] = const_cast<void*>(a->pointer);
}

GL_API void GL_APIENTRY glGenBuffers(GLsizei n, GLuint* buffers) {
  Context* c = current();
  if (c == nullptr) return;
  if (n < 0) return set_error(*c, GL_INVALID_VALUE);
  if (buffers == nullptr) return;
  for (GLsizei i = 0; i < n; ++i) {
    while (c->buffers.count(c->next_buffer_name) != 0 ||
           c->reserved_buffers.count(c->next_buffer_name) != 0) {
      ++c->next_buffer_name;
    }
    buffers[i] = c->next_buffer_name;
    c->reserved_buffers.insert(c->next_buffer_name++);
  }
}

GL_API void GL_APIENTRY glDeleteBuffers(GLsizei n, const GLuint* buffers) {
  Context* c = current();
  if (c == nullptr) return;
  if (n < 0) return set_error(*c, GL_INVALID_VALUE);
  if (buffers == nullptr) return;
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = buffers[i];
    if (name == 0) continue;
    c->buffers.erase(name);
    c->reserved_buffers.erase(name);
    if (c->array_buffer == name) c->array_buffer = 0;
    if (c->element_array_buffer == name) c->element_array_buffer = 0;
    for (gazelight::gles1::ArrayPointer* a :
         {&c->vertex_array, &c->normal_array, &c->color_array, &c->tex_coord_array, &c->point_size_array}) {
      if (a->buffer == name) a->buffer = 0, a->pointer = nullptr;
    }
  }
}

GL_API void GL_APIENTRY glBindBuffer(GLenum target, GLuint buffer) {
  Context* c = current();
  if (c == nullptr) return;
  if (target != GL_ARRAY_BUFFER && target != GL_ELEMENT_ARRAY_BUFFER) return set_error(*c, GL_INVALID_ENUM);
  if (buffer != 0) {
    c->buffers[buffer];  // a name becomes a buffer object when first bound
    c->reserved_buffers.erase(buffer);
  }
  (target == GL_ARRAY_BUFFER ? c->array_buffer : c->element_array_buffer) = buffer;
}

GL_API GLboolean GL_APIENTRY glIsBuffer(GLuint buffer) {
  Context* c = current();
  return c != nullptr && buffer != 0 && c->buffers.count(buffer) != 0 ? GL_TRUE : GL_FALSE;
}

GL_API void GL_APIENTRY glBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  Context* c = current();
  if (c == nullptr) return;
  if (target != GL_ARRAY_BUFFER && target != GL_ELEMENT_ARRAY_BUFFER) return set_error(*c, GL_INVALID_ENUM);
  if (usage != GL_STATIC_DRAW && usage != GL_DYNAMIC_DRAW) return set_error(*c, GL_INVALID_ENUM);
  if (size < 0) return set_error(*c, GL_INVALID_VALUE);
  const GLuint name = target == GL_ARRAY_BUFFER ? c->array_buffer : c->element_array_buffer;
  if (name == 0) return set_error(*c, GL_INVALID_OPERATION);
  constexpr GLsizeiptr kMaxBufferBytes = GLsizeiptr{1} << 30;
  if (size > kMaxBufferBytes) return set_error(*c, GL_OUT_OF_MEMORY);
  gazelight::gles1::BufferObject& b = c->buffers[name];
  b.data.assign(static_cast<size_t>(size), 0);
  if (data != nullptr && size > 0) std::memcpy(b.data.data(), data, static_cast<size_t>(size));
  b.usage = usage;
}

GL_API void GL_APIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
  Context* c = current();
  if (c == nullptr) return;
  if (target != GL_ARRAY_BUFFER && target != GL_ELEMENT_ARRAY_BUFFER) return set_error(*c, GL_INVALID_ENUM);
  const GLuint name = target == GL_ARRAY_BUFFER ? c->array_buffer : c->element_array_buffer;
  if (name == 0) return set_error(*c, GL_INVALID_OPERATION);
  gazelight::gles1::BufferObject& b = c->buffers[name];
  if (offset < 0 || size < 0 || static_cast<size_t>(offset) + static_cast<size_t>(size) > b.data.size()) {
    return set_error(*c, GL_INVALID_VALUE);
  }
  if (data != nullptr && size > 0) std::memcpy(b.data.data() + offset, data, static_cast<size_t>(size));
}

GL_API void GL_APIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  if (target != GL_ARRAY_BUFFER && target != GL_ELEMENT_ARRAY_BUFFER) return set_error(*c, GL_INVALID_ENUM);
  const GLuint name = target == GL_ARRAY_BUFFER ? c->array_buffer : c->element_array_buffer;
  if (name == 0) return set_error(*c, GL_INVALID_OPERATION);
  const gazelight::gles1::BufferObject& b = c->buffers[name];
  if (pname == GL_BUFFER_SIZE) {
    params[0] = static_cast<GLint>(b.data.size());
  } else if (pname == GL_BUFFER_USAGE) {
    params[0] = static_cast<GLint>(b.usage);
  } else {
    set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  Context* c = current();
  if (c == nullptr) return;
  if (!gazelight::gles1::valid_mode(mode)) return set_error(*c, GL_INVALID_ENUM);
  if (first < 0 || count < 0) return set_error(*c, GL_INVALID_VALUE);
  std::vector<uint32_t>& indices = c->scratch.indices;
  indices.resize(static_cast<size_t>(count));
  for (GLsizei i = 0; i < count; ++i) indices[static_cast<size_t>(i)] = static_cast<uint32_t>(first + i);
  gazelight::gles1::checked_draw(*c, mode, indices, true);
}

GL_API void GL_APIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  Context* c = current();
  if (c == nullptr) return;
  if (!gazelight::gles1::valid_mode(mode)) return set_error(*c, GL_INVALID_ENUM);
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT) return set_error(*c, GL_INVALID_ENUM);
  if (count < 0) return set_error(*c, GL_INVALID_VALUE);
  const size_t bytes = type == GL_UNSIGNED_BYTE ? 1 : 2;
  const uint8_t* source = nullptr;
  if (c->element_array_buffer != 0) {
    const gazelight::gles1::BufferObject& b = c->buffers[c->element_array_buffer];
    const auto offset = reinterpret_cast<uintptr_t>(indices);
    if (offset + bytes * static_cast<size_t>(count) > b.data.size())
      return set_error(*c, GL_INVALID_OPERATION);
    source = b.data.data() + offset;
  } else {
    if (indices == nullptr && count > 0) return set_error(*c, GL_INVALID_OPERATION);
    source = static_cast<const uint8_t*>(indices);
  }
  std::vector<uint32_t>& list = c->scratch.indices;
  list.resize(static_cast<size_t>(count));
  for (GLsizei i = 0; i < count; ++i) {
    uint16_t v = 0;
    std::memcpy(&v, source + static_cast<size_t>(i) * bytes, bytes);  // little-endian hosts
    list[static_cast<size_t>(i)] = bytes == 1 ? source[i] : v;
  }
  gazelight::gles1::checked_draw(*c, mode, list, false);
}

}  // extern "C"
// NOLINTEND(readability-identifier-naming)
