#include "gazelight/lighting/transform.hpp"

#include <cmath>

#include <glm/matrix.hpp>

namespace gazelight::lighting {

Light light_to_eye(const Light& light, const glm::mat4& modelview) {
  Light eye = light;
  eye.position = modelview * light.position;
  // GL transforms the spot direction by the upper 3×3 only (it is a direction, not a point).
  eye.spot_direction = glm::mat3(modelview) * light.spot_direction;
  return eye;
}

NormalTransform NormalTransform::from_modelview(const glm::mat4& modelview, NormalMode mode) {
  const glm::mat3 inverse = glm::inverse(glm::mat3(modelview));
  NormalTransform result;
  // GL multiplies the normal, as a row vector, by the inverse: n' = nᵀ·M⁻¹ = (M⁻¹)ᵀ·n.
  result.matrix = glm::transpose(inverse);
  if (mode == NormalMode::kRescale) {
    // GL 2.1 §2.11.3: f = 1/sqrt(m31² + m32² + m33²), the third row of M⁻¹ (glm is column-major).
    const float row_length = std::sqrt(inverse[0][2] * inverse[0][2] + inverse[1][2] * inverse[1][2] +
                                       inverse[2][2] * inverse[2][2]);
    result.matrix *= 1.0f / row_length;
  }
  result.normalize = mode == NormalMode::kNormalize;
  return result;
}

}  // namespace gazelight::lighting
