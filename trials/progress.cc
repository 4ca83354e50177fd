#include "lynxstack/trials/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace lynxstack::trials {

Progress::Progress(int total, std::FILE* out, std::string noun)
    : total_(total),
      noun_(std::move(noun)),
      out_(out),
      tty_(::isatty(::fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()) {}

std::string Progress::Line(int done, int total, double elapsed_s, int width,
                           const std::string& noun) {
  const int filled = total > 0 ? width * done / total : width;
  std::string bar = "[" + std::string(std::size_t(filled), '#') +
                    std::string(std::size_t(width - filled), '.') + "]";
  char b[96];
  const double rate = elapsed_s > 0 ? done / elapsed_s : 0.0;
  if (done > 0 && done < total && rate > 0) {
    const long left = std::lround((total - done) / rate);
    std::snprintf(b, sizeof b, " %d/%d  %.2f %s/s  %ld:%02ld left", done, total, rate, noun.c_str(),
                  left / 60, left % 60);
  } else {
    const long t = std::lround(elapsed_s);
    std::snprintf(b, sizeof b, " %d/%d  %.2f %s/s  %ld:%02ld elapsed", done, total, rate,
                  noun.c_str(), t / 60, t % 60);
  }
  return bar + b;
}

void Progress::Done(int done) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) {
    std::fprintf(out_, "\r%s", Line(done, total_, elapsed, 30, noun_).c_str());
    std::fflush(out_);
    return;
  }
  // A line every twentieth of the batch, and the last.
  const int step = std::max(1, total_ / 20);
  if (done == total_ || done - last_line_at_ >= step) {
    last_line_at_ = done;
    std::fprintf(out_, "%s: %s\n", noun_.c_str(), Line(done, total_, elapsed, 20, noun_).c_str());
    std::fflush(out_);
  }
}

void Progress::Finish() {
  if (tty_) std::fprintf(out_, "\n");
}

}  // namespace lynxstack::trials
