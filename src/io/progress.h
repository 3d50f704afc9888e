// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The progress bar of long runs: percentage of the stop condition, steps per
// second, ETA and the main measured quantity, redrawn in place on a
// terminal; on a pipe or a file, a plain log line every 15 seconds instead.
// Also the small formatting shared by the run driver's printouts.
#pragma once

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

namespace debond {

/// A length for people: nm, um or mm chosen by its magnitude (three
/// significant digits), e.g. 12.3 nm, 4.56 um, 1.20 mm; 0 is "0 um".
inline std::string formatLength(double metres) {
  const double a = std::abs(metres);
  if (!std::isfinite(metres)) return fmt::format("{} m", metres);
  if (a == 0) return "0 um";
  // Thresholds at what rounds to 1000 of the smaller unit (999.96 um is 1.00 mm).
  const char* unit = a < 999.5e-9 ? "nm" : a < 999.5e-6 ? "um" : a < 0.9995 ? "mm" : "m";
  const double scale = a < 999.5e-9 ? 1e9 : a < 999.5e-6 ? 1e6 : a < 0.9995 ? 1e3 : 1;
  const double v = metres * scale;
  // Three significant digits without an exponent: 1.23, 12.3, 123.
  const int decimals = std::abs(v) >= 99.95 ? 0 : std::abs(v) >= 9.995 ? 1 : 2;
  return fmt::format("{:.{}f} {}", v, decimals, unit);
}

/// Time left from the fraction done: none until 1 % of the work and 2 s
/// have passed since the first call (the start of a run or a resume), then
/// the mean rate since that first call, which smooths the step-to-step
/// jitter.
class EtaEstimator {
 public:
  static constexpr double kMinFraction = 0.01;
  static constexpr double kMinSeconds = 2;

  std::optional<double> update(double elapsed, double fraction) {
    if (!m_started) {
      m_started = true;
      m_t0 = elapsed;
      m_f0 = fraction;
    }
    const double done = fraction - m_f0, seconds = elapsed - m_t0;
    if (done < kMinFraction || seconds < kMinSeconds) return std::nullopt;
    return std::max(0.0, (1 - fraction) * seconds / done);
  }

 private:
  bool m_started = false;
  double m_t0 = 0, m_f0 = 0;
};

class Progress {
 public:
  explicit Progress(std::string quantity) : m_quantity(std::move(quantity)), m_tty(isatty(2)) {}

  /// `fraction` of the stop condition done after `steps`; `value` is shown,
  /// and the loading displacement `displacement` (unit: m) when given.
  void update(double fraction, std::int64_t steps, double value, bool force = false,
              std::optional<double> displacement = std::nullopt) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = this->elapsed();
    if (m_first) {
      m_first = false;
      m_firstStep = steps;
      m_firstElapsed = elapsed;
    }
    const std::optional<double> eta = m_eta.update(elapsed, fraction);
    if (!force && now - m_lastDraw < std::chrono::duration<double>(m_tty ? 0.2 : 15.0)) return;
    m_lastDraw = now;
    const double seconds = elapsed - m_firstElapsed;
    const double rate = seconds > 0 ? double(steps - m_firstStep) / seconds : 0;
    constexpr int kWidth = 30;
    const int filled = std::clamp(int(fraction * kWidth), 0, kWidth);
    const std::string bar =
        std::string(std::size_t(filled), '#') + std::string(std::size_t(kWidth - filled), '.');
    std::string line =
        fmt::format("[{}] {:5.1f}%  {:>8.0f} steps/s  ETA {:>6}  {} {:.4g}", bar, 100 * fraction,
                    rate, eta ? formatSeconds(*eta) : std::string("--"), m_quantity,
                    value + 0.0);  // + 0.0: a negative zero prints as 0
    if (displacement) line += "  d = " + formatLength(*displacement);
    if (m_tty)
      fmt::print(stderr, "\r{}\x1b[K", line);
    else
      fmt::print(stderr, "{}\n", line);
  }
  void finish() {
    if (m_tty) fmt::print(stderr, "\n");
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }
  static std::string formatSeconds(double s) {
    if (s >= 3600) return fmt::format("{}h{:02d}m", int(s / 3600), int(s / 60) % 60);
    if (s >= 60) return fmt::format("{}m{:02d}s", int(s / 60), int(s) % 60);
    return fmt::format("{:.1f}s", s);
  }

 private:
  std::string m_quantity;
  bool m_tty;
  bool m_first = true;
  std::int64_t m_firstStep = 0;
  double m_firstElapsed = 0;
  EtaEstimator m_eta;
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point m_lastDraw{};
};

}  // namespace debond
