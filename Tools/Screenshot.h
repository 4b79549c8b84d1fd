// Offscreen pictures of a multi-material surface for m3c --screenshot.
#ifndef m3c_Screenshot_h
#define m3c_Screenshot_h

#include <string>

class vtkPolyData;

namespace m3c
{
struct ScreenshotOptions
{
  int Width = 1200;
  int Height = 900;
  // Remove the triangles whose centre lies beyond the middle of the bounding box along x,
  // so that the interfaces between materials inside show.
  bool CutAway = false;
};

// Renders the surface offscreen and writes it as a PNG: each triangle coloured by its
// material (BoundaryLabels component 0: the material it bounds, never the background),
// distinct materials in distinct colours, the camera framing the whole surface.
// Throws std::runtime_error with a one-line reason on failure (no display, empty
// surface, unwritable file).
void SaveScreenshot(
  vtkPolyData* surface, const ScreenshotOptions& options, const std::string& path);
}

#endif
