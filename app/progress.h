// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The progress bar of long runs: percentage of the stop condition, steps per
// second, ETA and the main measured quantity, redrawn in place on a
// terminal; on a pipe or a file, a plain log line every 15 seconds instead.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <string>

#include <fmt/format.h>

namespace debond {

class Progress {
 public:
  explicit Progress(std::string quantity) : m_quantity(std::move(quantity)), m_tty(isatty(2)) {}

  /// `fraction` of the stop condition done after `steps`; `value` is shown.
  void update(double fraction, std::int64_t steps, double value, bool force = false) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - m_lastDraw < std::chrono::duration<double>(m_tty ? 0.2 : 15.0)) return;
    m_lastDraw = now;
    const double elapsed = this->elapsed();
    const double rate = elapsed > 0 ? double(steps - m_firstStep) / elapsed : 0;
    const double done = std::max(fraction - m_firstFraction, 1e-9);
    const double eta = elapsed * (1 - fraction) / done;
    constexpr int kWidth = 30;
    const int filled = std::clamp(int(fraction * kWidth), 0, kWidth);
    const std::string bar =
        std::string(std::size_t(filled), '#') + std::string(std::size_t(kWidth - filled), '.');
    const std::string line =
        fmt::format("[{}] {:5.1f}%  {:>8.0f} steps/s  ETA {:>6}  {} {:.4g}", bar, 100 * fraction,
                    rate, formatSeconds(eta), m_quantity, value);
    if (m_first) {
      m_first = false;
      m_firstStep = steps;
      m_firstFraction = fraction;
    }
    if (m_tty) fmt::print(stderr, "\r{}", line);
    else fmt::print(stderr, "{}\n", line);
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
    return fmt::format("{}s", int(s));
  }

 private:
  std::string m_quantity;
  bool m_tty;
  bool m_first = true;
  std::int64_t m_firstStep = 0;
  double m_firstFraction = 0;
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point m_lastDraw{};
};

}  // namespace debond
