// Stage: view. See sample_offsets.h.
#include "renderer/view/sample_offsets.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace zbuf {
namespace {

// The OpenGL Programming Guide's jitter.h (Silicon Graphics, 1993): values in (-0.5, 0.5)
// with a roughly Gaussian spread around the pixel centre, for accFrustum anti-aliasing.
constexpr double kJ2[][2] = {{0.246490, 0.249999}, {-0.246490, -0.249999}};
constexpr double kJ3[][2] = {{-0.373411, -0.250550}, {0.256263, 0.368119}, {0.117148, -0.117570}};
constexpr double kJ4[][2] = {{-0.208147, 0.353730}, {0.203849, -0.353780}, {-0.292626, -0.149945}, {0.296924, 0.149994}};
constexpr double kJ8[][2] = {{-0.334818, 0.435331}, {0.286438, -0.393495}, {0.459462, 0.141540}, {-0.414498, -0.192829},
                             {-0.183790, 0.082102}, {-0.079263, -0.317383}, {0.102254, 0.299133}, {0.164216, -0.054399}};
constexpr double kJ15[][2] = {{0.285561, 0.188437},   {0.360176, -0.065688},  {-0.111751, 0.275019},
                              {-0.055918, -0.215197}, {-0.080231, -0.470965}, {0.138721, 0.409168},
                              {0.384120, 0.458500},   {-0.454968, 0.134088},  {0.179271, -0.331196},
                              {-0.307049, -0.364927}, {0.105354, -0.010099},  {-0.154180, 0.021794},
                              {-0.370135, -0.116425}, {0.451636, -0.300013},  {-0.370610, 0.387504}};
constexpr double kJ24[][2] = {{0.030245, 0.136384},   {0.018865, -0.348867},  {-0.350114, -0.472309},
                              {0.222181, 0.149524},   {-0.393670, -0.266873}, {0.404568, 0.230436},
                              {0.098381, 0.465337},   {0.462671, 0.442116},   {0.400373, -0.212720},
                              {-0.409988, 0.263345},  {-0.115878, -0.001981}, {0.348425, -0.009237},
                              {-0.464016, 0.066467},  {-0.138674, -0.468006}, {0.144932, -0.022780},
                              {-0.250195, 0.150161},  {-0.181400, -0.264219}, {0.196097, -0.234139},
                              {-0.311082, -0.078815}, {0.268379, 0.366778},   {-0.040601, 0.327109},
                              {-0.234392, 0.354659},  {-0.003102, -0.154402}, {0.297997, -0.417965}};
constexpr double kJ66[][2] = {
    {0.266377, -0.218171},  {-0.170919, -0.429368}, {0.047356, -0.387135},  {-0.430063, 0.363413},
    {-0.221638, -0.313768}, {0.124758, -0.197109},  {-0.400021, 0.482195},  {0.247882, 0.152010},
    {-0.286709, -0.470214}, {-0.426790, 0.004977},  {-0.361249, -0.104549}, {-0.040643, 0.123453},
    {-0.189296, 0.438963},  {-0.453521, -0.299889}, {0.408216, -0.457699},  {0.328973, -0.101914},
    {-0.055540, -0.477952}, {0.194421, 0.453510},   {0.404051, 0.224974},   {0.310136, 0.419700},
    {-0.021743, 0.403898},  {-0.466210, 0.248839},  {0.341369, 0.081490},   {0.124156, -0.016859},
    {-0.461321, -0.176661}, {0.013210, 0.234401},   {0.174258, -0.311854},  {0.294061, 0.263364},
    {-0.114836, 0.328189},  {0.041206, -0.106205},  {0.079227, 0.345021},   {-0.109319, -0.242380},
    {0.425005, -0.332397},  {0.009146, 0.015098},   {-0.339084, -0.355707}, {-0.224596, -0.189548},
    {0.083475, 0.117028},   {0.295962, -0.334699},  {0.452998, 0.025397},   {0.206511, -0.104668},
    {0.447544, -0.096004},  {-0.108006, -0.002471}, {-0.380810, 0.130036},  {-0.242440, 0.186934},
    {-0.200363, 0.070863},  {-0.344844, -0.230814}, {0.408660, 0.345826},   {-0.233016, 0.305203},
    {0.158475, -0.430762},  {0.486972, 0.139163},   {-0.301610, 0.009319},  {0.282245, -0.458671},
    {0.482046, 0.443890},   {-0.121527, 0.210223},  {-0.477606, -0.424878}, {-0.083941, -0.121440},
    {-0.345773, 0.253779},  {0.234646, 0.034549},   {0.394102, -0.210901},  {-0.312571, 0.397656},
    {0.200906, 0.333293},   {0.018703, -0.261792},  {-0.209349, -0.065383}, {0.076248, 0.478538},
    {-0.073036, -0.355064}, {0.145087, 0.221726}};

template <std::size_t N>
std::vector<glm::dvec2> table(const double (&t)[N][2]) {
  std::vector<glm::dvec2> out;
  for (const auto& p : t) out.push_back({p[0], p[1]});
  return out;
}

// phi_b(k): k's base-b digits mirrored about the point (base 2: van der Corput's sequence).
// Every step is exact in binary for base 2, so the offsets are the same bits as ever.
double radicalInverse(unsigned k, unsigned base) {
  double x = 0, f = 1.0 / base;
  for (; k; k /= base, f /= base) x += f * (k % base);
  return x;
}

void checkCount(int n) {
  if (n < 1 || n > kMaxSamples)
    throw ViewError("samples must be between 1 and " + std::to_string(kMaxSamples) + " (it is " + std::to_string(n) + ")");
}

}  // namespace

bool isJitterTableSize(int n) { return n == 2 || n == 3 || n == 4 || n == 8 || n == 15 || n == 24 || n == 66; }

std::vector<glm::dvec2> sampleOffsets(int n) {
  checkCount(n);
  switch (n) {
    case 1: return {{0, 0}};
    case 2: return table(kJ2);
    case 3: return table(kJ3);
    case 4: return table(kJ4);
    case 8: return table(kJ8);
    case 15: return table(kJ15);
    case 24: return table(kJ24);
    case 66: return table(kJ66);
    default: break;
  }
  int m = 0;
  while ((1 << m) < n) ++m;
  std::vector<glm::dvec2> out;
  for (int k = 0; k < n; ++k)
    out.push_back({(k + 0.5) / n - 0.5, radicalInverse(unsigned(k), 2) + 1.0 / (2 << m) - 0.5});
  return out;
}

std::vector<glm::dvec2> lensOffsets(int n) {
  checkCount(n);
  if (n == 1) return {{0, 0}};
  std::vector<glm::dvec2> out;
  for (int k = 0; k < n; ++k) {
    // Concentric map of the square [-1, 1]^2 onto the disc: the larger coordinate is the radius.
    const double a = 2 * radicalInverse(unsigned(k + 1), 5) - 1, b = 2 * radicalInverse(unsigned(k + 1), 7) - 1;
    if (a == 0 && b == 0) {
      out.push_back({0, 0});
      continue;
    }
    const double quarter = std::numbers::pi / 4;
    const double r = std::abs(a) > std::abs(b) ? a : b;
    const double theta = std::abs(a) > std::abs(b) ? quarter * (b / a) : 2 * quarter - quarter * (a / b);
    out.push_back({r * std::cos(theta), r * std::sin(theta)});
  }
  return out;
}

std::vector<double> shutterTimes(int n) {
  checkCount(n);
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) order[std::size_t(k)] = k;
  // Pass k takes the stratum whose rank is phi_3(k + 1)'s rank among the N values.
  std::stable_sort(order.begin(), order.end(), [](int a, int b) {
    return radicalInverse(unsigned(a + 1), 3) < radicalInverse(unsigned(b + 1), 3);
  });
  std::vector<double> times(static_cast<std::size_t>(n));
  for (int rank = 0; rank < n; ++rank) times[std::size_t(order[std::size_t(rank)])] = (rank + 0.5) / n;
  return times;
}

}  // namespace zbuf
