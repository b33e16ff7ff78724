// The runs of a sweep: their parameter values as functions of (sweep, run index) only.

#include <cmath>
#include <numeric>

#include "sweep/sweep.h"

namespace myospace::sweep {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double uniformOpen01(std::uint64_t seed, std::uint64_t run, std::uint64_t stream) {
  std::uint64_t s = seed;
  std::uint64_t x = splitmix64(s) ^ (run * 0xD1B54A32D192ED03ull);
  x = splitmix64(x) ^ (stream * 0x8CB92BA72F3D8DD7ull);
  const std::uint64_t r = splitmix64(x);
  return (static_cast<double>(r >> 11) + 0.5) * 0x1.0p-53;  // (0, 1), never 0 or 1
}

double normalQuantile(double p) {
  // Acklam's rational approximation (relative error < 1.15e-9), then one Halley step on
  // Phi(x) - p with erfc, which brings it to double precision.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  MYO_DEMAND(p > 0 && p < 1, "normalQuantile needs p in (0, 1)");
  const double low = 0.02425;
  double x;
  if (p < low) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p <= 1 - low) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  } else {
    const double q = std::sqrt(-2 * std::log(1 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2 * 3.14159265358979323846) * std::exp(x * x / 2);
  return x - u / (1 + x * u / 2);
}

namespace {

constexpr long kMaxRuns = 1L << 40;

double fromDistribution(const ParameterSpec& p, double u) {
  switch (p.distribution) {
    case Distribution::Uniform: return p.a + (p.b - p.a) * u;
    case Distribution::Normal: return p.a + p.b * normalQuantile(u);
    case Distribution::LogNormal: return p.a * std::exp(p.b * normalQuantile(u));
    case Distribution::None: break;
  }
  MYO_DEMAND(false, "a sampled parameter without a distribution");
  return 0;
}

}  // namespace

Design::Design(const Sweep& sweep) : m_sweep(&sweep) {
  const auto& ps = sweep.parameters;
  auto tooMany = [&](const std::string& what) {
    throw InputError(sweep.source, "<sweep>", what + ": more than 2^40 runs");
  };
  switch (sweep.design) {
    case DesignKind::Grid: {
      m_runs = 1;
      for (const ParameterSpec& p : ps) {
        if (static_cast<double>(m_runs) * static_cast<double>(p.values.size()) > static_cast<double>(kMaxRuns))
          tooMany("the grid");
        m_runs *= static_cast<long>(p.values.size());
      }
      break;
    }
    case DesignKind::List: m_runs = ps.empty() ? 0 : static_cast<long>(ps.front().values.size()); break;
    case DesignKind::OneAtATime: {
      m_runs = 1;  // the baseline
      for (const ParameterSpec& p : ps) {
        m_oat_offsets.push_back(m_runs);
        m_runs += static_cast<long>(p.values.size());
      }
      if (m_runs > kMaxRuns) tooMany("one_at_a_time");
      break;
    }
    case DesignKind::Random: m_runs = sweep.samples; break;
    case DesignKind::LatinHypercube: {
      m_runs = sweep.samples;
      if (m_runs > (1L << 31)) throw InputError(sweep.source, "<design>", "latin_hypercube: at most 2^31 samples");
      for (size_t j = 0; j < ps.size(); ++j) {
        std::vector<std::uint32_t> perm(static_cast<size_t>(m_runs));
        std::iota(perm.begin(), perm.end(), 0u);
        // Fisher-Yates from a stream of its own per parameter
        std::uint64_t state = sweep.seed ^ (0xA0761D6478BD642Full * (j + 1));
        for (size_t i = perm.size(); i > 1; --i) {
          const std::uint64_t r = splitmix64(state);
          // multiply-shift: an unbiased-enough index in [0, i) for i < 2^32
          const size_t k = static_cast<size_t>(((r >> 32) * static_cast<std::uint64_t>(i)) >> 32);
          std::swap(perm[i - 1], perm[k]);
        }
        m_strata.push_back(std::move(perm));
      }
      break;
    }
  }
  if (m_runs < 1) throw InputError(sweep.source, "<sweep>", "the design has no runs");
}

std::vector<double> Design::values(long index) const {
  MYO_DEMAND(index >= 0 && index < m_runs, "run index out of range");
  const auto& ps = m_sweep->parameters;
  std::vector<double> v(ps.size());
  switch (m_sweep->design) {
    case DesignKind::Grid: {
      long rest = index;
      for (size_t j = ps.size(); j-- > 0;) {
        const long n = static_cast<long>(ps[j].values.size());
        v[j] = ps[j].values[static_cast<size_t>(rest % n)];
        rest /= n;
      }
      break;
    }
    case DesignKind::List:
      for (size_t j = 0; j < ps.size(); ++j) v[j] = ps[j].values[static_cast<size_t>(index)];
      break;
    case DesignKind::OneAtATime: {
      for (size_t j = 0; j < ps.size(); ++j) v[j] = ps[j].nominal;
      const int j = variedParameter(index);
      if (j >= 0) v[static_cast<size_t>(j)] = ps[static_cast<size_t>(j)].values[static_cast<size_t>(index - m_oat_offsets[static_cast<size_t>(j)])];
      break;
    }
    case DesignKind::Random:
      for (size_t j = 0; j < ps.size(); ++j) v[j] = fromDistribution(ps[j], uniformOpen01(m_sweep->seed, static_cast<std::uint64_t>(index), j));
      break;
    case DesignKind::LatinHypercube:
      for (size_t j = 0; j < ps.size(); ++j) {
        const double u = (m_strata[j][static_cast<size_t>(index)] + uniformOpen01(m_sweep->seed, static_cast<std::uint64_t>(index), j)) /
                         static_cast<double>(m_runs);
        v[j] = fromDistribution(ps[j], u);
      }
      break;
  }
  return v;
}

int Design::variedParameter(long index) const {
  if (m_sweep->design != DesignKind::OneAtATime || index == 0) return -1;
  for (size_t j = m_oat_offsets.size(); j-- > 0;)
    if (index >= m_oat_offsets[j] && static_cast<size_t>(index - m_oat_offsets[j]) < m_sweep->parameters[j].values.size())
      return static_cast<int>(j);
  return -1;
}

}  // namespace myospace::sweep
