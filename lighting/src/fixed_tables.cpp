// Tables of the fixed-point path, computed at compile time (constexpr double arithmetic, so no
// floating point runs on the target).
#include <array>
#include <cstdint>

#include "fixed_math.hpp"

namespace gazelight::lighting::fixed {
namespace {

constexpr double natural_log(double x) {  // x in [0.5, 4]: 2·atanh((x − 1)/(x + 1))
  const double t = (x - 1.0) / (x + 1.0);
  double term = t, sum = 0.0;
  for (int k = 0; k < 60; ++k) {
    sum += term / (2 * k + 1);
    term *= t * t;
  }
  return 2.0 * sum;
}

constexpr double exponential(double x) {  // |x| ≤ 1
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 30; ++k) {
    term *= x / k;
    sum += term;
  }
  return sum;
}

constexpr double inverse_sqrt(double x) {  // x in [1, 4]
  double y = 0.75;
  for (int i = 0; i < 40; ++i) y = y * (1.5 - 0.5 * x * y * y);
  return y;
}

constexpr uint32_t to_q30(double v) {
  // NOLINTNEXTLINE(bugprone-incorrect-roundings): table entries are never negative
  return static_cast<uint32_t>(v * 1073741824.0 + 0.5);
}

constexpr double kLn2 = 0.693147180559945309417;

template <size_t N, typename F>
constexpr std::array<uint32_t, N> make_table(F f) {
  std::array<uint32_t, N> table{};
  for (size_t i = 0; i < N; ++i) table[i] = to_q30(f(static_cast<double>(i)));
  return table;
}

}  // namespace

constexpr std::array<uint32_t, kRsqrtTableSize> kRsqrtTable =
    make_table<kRsqrtTableSize>([](double i) { return inverse_sqrt(1.0 + (i + 0.5) / 64.0); });
constexpr std::array<uint32_t, (1 << kLog2TableBits) + 1> kLog2Table = make_table<(1 << kLog2TableBits) + 1>(
    [](double i) { return natural_log(1.0 + i / (1 << kLog2TableBits)) / kLn2; });
constexpr std::array<uint32_t, (1 << kExp2TableBits) + 1> kExp2Table = make_table<(1 << kExp2TableBits) + 1>(
    [](double i) { return exponential(kLn2 * i / (1 << kExp2TableBits)); });

}  // namespace gazelight::lighting::fixed
