#include "ProgressBar.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace m3c::tool
{
void ProgressBar::Update(double fraction)
{
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
  if (!this->Enabled || percent == this->LastPercent)
  {
    return;
  }
  this->LastPercent = percent;
  constexpr int width = 40;
  const int filled = percent * width / 100;
  std::fprintf(stderr, "\rmeshing [%s%s] %3d%%", std::string(filled, '#').c_str(),
    std::string(width - filled, '.').c_str(), percent);
  std::fflush(stderr);
  this->Drawn = true;
}

void ProgressBar::Finish()
{
  if (this->Drawn)
  {
    this->Update(1.0);
    std::fputc('\n', stderr);
    this->Drawn = false;
  }
}

void ProgressBar::Abandon()
{
  if (this->Drawn)
  {
    std::fputs("\r\033[K", stderr);
    this->Drawn = false;
  }
}

ProgressBar& TheProgressBar()
{
  static ProgressBar bar;
  return bar;
}
}
