// libFuzzer harness of the filter chain: bytes -> a small label image (dims 1..8 per
// axis, uint8/int16/int32/int64/float labels, sometimes spacing, origin and a rotated or
// mirrored direction matrix) and random properties of vtkMultiMaterialMarchingCubes,
// then sometimes vtkMultiMaterialSmooth and sometimes vtkMultiMaterialDecimate with random
// settings. Either the extractor fails with an error and an empty output, or every output
// keeps every invariant of Documentation/Conventions.md (mmtest::CheckInvariants), what its filter
// promises besides, and is the same with sequential execution.
#include "ByteStream.h"
#include "DecimationChecks.h"
#include "MeshChecks.h"
#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace
{
[[noreturn]] void Fail(const std::string& what, const std::string& where)
{
  std::fprintf(stderr, "FuzzFilterChain: %s\n  input: %s\n", what.c_str(), where.c_str());
  std::fflush(stderr);
  std::abort();
}

// Candidate labels: small ones (dense junctions) and extremes of the wider types.
const long long LabelPool[] = { 0, 1, 2, 3, 4, 5, 7, 9, -1, -2, 100, 127, 255, -128, 1000, 32767,
  -32768, 65535, 70000, 2147483647LL, -2147483647LL - 1, 1LL << 40, -(1LL << 40), (1LL << 24) };

template <typename T>
bool Representable(long long v)
{
  if (std::is_floating_point<T>::value)
  {
    return std::llabs(v) <= (1LL << 24); // exact in float
  }
  return v >= static_cast<long long>(std::numeric_limits<T>::lowest()) &&
    v <= static_cast<long long>(std::numeric_limits<T>::max());
}

struct Case
{
  std::string Text;
  int Dims[3];
  bool NonIntegral = false;
  std::set<long long> Present;
};

template <typename T>
vtkSmartPointer<vtkDataArray> MakeLabels(mmtest::ByteStream& in, Case& c)
{
  std::vector<long long> labels;
  const int count = 1 + in.Next() % 8;
  for (int i = 0; i < count; ++i)
  {
    const std::uint8_t b = in.Next();
    // Mostly small labels; the pool's extremes now and then.
    long long v = b < 200 ? b % 10 : LabelPool[b % (sizeof(LabelPool) / sizeof(LabelPool[0]))];
    if (!Representable<T>(v))
    {
      v = b % 10;
    }
    labels.push_back(v);
  }
  auto array = vtkSmartPointer<vtkAOSDataArrayTemplate<T>>::New();
  array->SetName("labels");
  const vtkIdType n = static_cast<vtkIdType>(c.Dims[0]) * c.Dims[1] * c.Dims[2];
  array->SetNumberOfValues(n);
  const std::uint8_t pattern = in.Next() % 3;
  for (vtkIdType p = 0; p < n; ++p)
  {
    const std::uint8_t b = in.Next();
    const long long v = pattern == 0 ? labels[b % count]
      : pattern == 1                 ? labels[b < 160 ? 0 : b % count]
                                     : labels[(p / (1 + b % 3)) % count];
    array->SetValue(p, static_cast<T>(v));
    c.Present.insert(v);
  }
  if (std::is_floating_point<T>::value && n > 0 && in.Next() == 0xA5)
  {
    // A non-integral or NaN value: the filter must refuse the array.
    const std::uint8_t b = in.Next();
    array->SetValue(b % n, b & 1 ? static_cast<T>(0.5) : std::numeric_limits<T>::quiet_NaN());
    c.NonIntegral = true;
  }
  return array;
}

struct Output
{
  std::vector<double> Points;
  std::vector<vtkIdType> Cells;
  std::vector<double> Labels;
};

Output Snapshot(vtkPolyData* mesh)
{
  Output o;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    o.Points.insert(o.Points.end(), x, x + 3);
  }
  for (vtkCellArray* cells : { mesh->GetPolys(), mesh->GetLines() })
  {
    vtkIdType npts;
    const vtkIdType* pts;
    for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
    {
      o.Cells.push_back(npts);
      o.Cells.insert(o.Cells.end(), pts, pts + npts);
    }
  }
  if (vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels"))
  {
    for (vtkIdType i = 0; i < labels->GetNumberOfValues(); ++i)
    {
      o.Labels.push_back(labels->GetVariantValue(i).ToDouble());
    }
  }
  return o;
}

// What the stages after the extractor are checked with.
struct Context
{
  long long Background;
  mmtest::InvariantOptions Options;
  const double* Spacing;
  bool CompareSequential;
  mmtest::SilentOutputWindow* Quiet;
};

// Sometimes the smoothing filter, with random valid settings: the contract still holds,
// cells and labels stay, no point moves beyond the bound, threads do not matter. Returns
// the surface for the next stage (the input when it is not smoothed).
vtkSmartPointer<vtkPolyData> SmoothAndCheck(
  vtkPolyData* output, mmtest::ByteStream& in, Case& c, const Context& context)
{
  const std::uint8_t smoothing = in.Next();
  if (!(smoothing & 1) || output->GetNumberOfCells() == 0)
  {
    return output;
  }
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputData(output);
  smooth->SetNumberOfIterations((smoothing >> 1) % 24);
  smooth->SetSmoothingMethod(
    smoothing & 64 ? vtkMultiMaterialSmooth::LAPLACIAN : vtkMultiMaterialSmooth::WINDOWED_SINC);
  smooth->SetRelaxationFactor(0.05 + 0.95 * in.Next() / 255.0);
  smooth->SetPassBand(0.02 + 1.9 * in.Next() / 255.0);
  c.Text += " smoothing " + std::to_string(smooth->GetNumberOfIterations()) +
    (smoothing & 64 ? " laplacian" : " sinc") + " relaxation " +
    std::to_string(smooth->GetRelaxationFactor()) + " pass band " +
    std::to_string(smooth->GetPassBand());
  smooth->Update();
  if (smooth->GetErrorCode() != 0 || context.Quiet->Errors > 0)
  {
    Fail("smoothing refused a valid surface", c.Text);
  }
  vtkSmartPointer<vtkPolyData> smoothed = smooth->GetOutput();
  const mmtest::InvariantReport after =
    mmtest::CheckInvariants(smoothed, context.Background, context.Options);
  if (!after.ok())
  {
    Fail("invariants after smoothing: " + mmtest::Describe(after), c.Text);
  }
  const Output before = Snapshot(output), now = Snapshot(smoothed);
  if (now.Cells != before.Cells || now.Labels != before.Labels)
  {
    Fail("smoothing changed cells or labels", c.Text);
  }
  const double* spacing = context.Spacing;
  const double bound =
    0.5 * std::min({ std::fabs(spacing[0]), std::fabs(spacing[1]), std::fabs(spacing[2]) });
  for (std::size_t i = 0; i < before.Points.size(); i += 3)
  {
    const double dx = now.Points[i] - before.Points[i],
                 dy = now.Points[i + 1] - before.Points[i + 1],
                 dz = now.Points[i + 2] - before.Points[i + 2];
    if (std::sqrt(dx * dx + dy * dy + dz * dz) > bound * (1 + 1e-6) + 1e-6 * (1 + bound))
    {
      Fail("a point moved farther than the constraint distance", c.Text);
    }
  }
  if (context.CompareSequential)
  {
    vtkNew<vtkMultiMaterialSmooth> again;
    again->SetInputData(output);
    again->SetNumberOfIterations(smooth->GetNumberOfIterations());
    again->SetSmoothingMethod(smooth->GetSmoothingMethod());
    again->SetRelaxationFactor(smooth->GetRelaxationFactor());
    again->SetPassBand(smooth->GetPassBand());
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config(std::string("Sequential")), [&] { again->Update(); });
    if (Snapshot(again->GetOutput()).Points != now.Points)
    {
      Fail("smoothing differs with the sequential backend", c.Text);
    }
  }
  return smoothed;
}

// Sometimes the decimation filter, with a random method, target and error bound: the
// contract still holds, and so does what vtkMultiMaterialDecimate.h promises: the same
// material pairs, every corner node in place, each material's components and Euler
// characteristic, the error bound, points in place for vertex removal, line segments
// passed through, the same output with the sequential backend.
void DecimateAndCheck(vtkPolyData* surface, mmtest::ByteStream& in, Case& c, const Context& context)
{
  const std::uint8_t settings = in.Next();
  if (!(settings & 1) || surface->GetNumberOfCells() == 0)
  {
    return;
  }
  const double* spacing = context.Spacing;
  const double voxel =
    std::min({ std::fabs(spacing[0]), std::fabs(spacing[1]), std::fabs(spacing[2]) });
  const int method = settings & 2 ? vtkMultiMaterialDecimate::EDGE_COLLAPSE
                                  : vtkMultiMaterialDecimate::VERTEX_REMOVAL;
  const double target = in.Next() / 255.0;
  // Unbounded half of the time, else from 0 to two voxels.
  const std::uint8_t error = in.Next();
  const double maximumError = error < 128 ? VTK_DOUBLE_MAX : (error - 128) / 64.0 * voxel;
  vtkNew<vtkMultiMaterialDecimate> decimate;
  decimate->SetInputData(surface);
  decimate->SetDecimationMethod(method);
  decimate->SetTargetReduction(target);
  decimate->SetMaximumError(maximumError);
  c.Text += std::string(" decimation ") +
    (method == vtkMultiMaterialDecimate::EDGE_COLLAPSE ? "edge-collapse" : "vertex-removal") +
    " target " + std::to_string(target) + " max error " +
    (error < 128 ? std::string("none") : std::to_string(maximumError));
  decimate->Update();
  if (decimate->GetErrorCode() != 0 || context.Quiet->Errors > 0)
  {
    Fail("decimation refused a valid surface", c.Text);
  }
  vtkPolyData* decimated = decimate->GetOutput();
  const double achieved = decimate->GetAchievedReduction();
  const Output before = Snapshot(surface), now = Snapshot(decimated);
  if (surface->GetNumberOfLines() != 0)
  {
    if (achieved != 0 || now.Points != before.Points || now.Cells != before.Cells ||
      now.Labels != before.Labels)
    {
      Fail("decimation changed line segments", c.Text);
    }
    return;
  }

  const mmtest::InvariantReport after =
    mmtest::CheckInvariants(decimated, context.Background, context.Options);
  if (!after.ok())
  {
    Fail("invariants after decimation: " + mmtest::Describe(after), c.Text);
  }
  if (mmtest::MaterialPairs(decimated) != mmtest::MaterialPairs(surface))
  {
    Fail("decimation changed the set of material pairs", c.Text);
  }
  if (mmtest::MissingCorners(surface, decimated) != 0)
  {
    Fail("decimation lost or moved a corner node", c.Text);
  }
  if (mmtest::MaterialTopology(decimated, context.Background) !=
    mmtest::MaterialTopology(surface, context.Background))
  {
    Fail("decimation changed a material's components or Euler characteristic", c.Text);
  }
  const double removed = 1.0 -
    static_cast<double>(decimated->GetNumberOfCells()) /
      static_cast<double>(surface->GetNumberOfCells());
  if (std::fabs(achieved - removed) > 1e-12)
  {
    Fail("AchievedReduction " + std::to_string(achieved) + " but " + std::to_string(removed) +
        " of the triangles removed",
      c.Text);
  }
  const double distance = error >= 128 ? mmtest::SampledHausdorff(surface, decimated) : 0;
  if (distance > maximumError + 1e-9 * (1 + maximumError))
  {
    Fail("decimated surface " + std::to_string(distance) + " from its input, beyond MaximumError",
      c.Text);
  }
  if (method == vtkMultiMaterialDecimate::VERTEX_REMOVAL)
  {
    std::set<std::array<double, 3>> original;
    for (std::size_t i = 0; i < before.Points.size(); i += 3)
    {
      original.insert({ before.Points[i], before.Points[i + 1], before.Points[i + 2] });
    }
    for (std::size_t i = 0; i < now.Points.size(); i += 3)
    {
      if (!original.count({ now.Points[i], now.Points[i + 1], now.Points[i + 2] }))
      {
        Fail("vertex removal moved a point", c.Text);
      }
    }
  }
  if (context.CompareSequential)
  {
    vtkNew<vtkMultiMaterialDecimate> again;
    again->SetInputData(surface);
    again->SetDecimationMethod(method);
    again->SetTargetReduction(target);
    again->SetMaximumError(maximumError);
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config(std::string("Sequential")), [&] { again->Update(); });
    const Output sequential = Snapshot(again->GetOutput());
    if (sequential.Points != now.Points || sequential.Cells != now.Cells ||
      sequential.Labels != now.Labels)
    {
      Fail("decimation differs with the sequential backend", c.Text);
    }
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static mmtest::SilentOutputWindow* quiet = []
  {
    mmtest::SilentOutputWindow* w = mmtest::SilentOutputWindow::New();
    vtkOutputWindow::SetInstance(w);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    return w;
  }();
  mmtest::ByteStream in{ data, size };
  Case c;
  const int type = in.Next() % 5;
  for (int& d : c.Dims)
  {
    d = 1 + in.Next() % 8;
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(c.Dims);
  const std::uint8_t geometry = in.Next();
  double spacing[3] = { 1, 1, 1 }, origin[3] = { 0, 0, 0 };
  if (geometry & 1)
  {
    const double choices[] = { 0.5, 1, 2, 0.3, 1.7, 3 };
    for (int a = 0; a < 3; ++a)
    {
      spacing[a] = choices[in.Next() % 6];
      origin[a] = (static_cast<int>(in.Next()) - 128) / 8.0;
    }
  }
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  if (geometry & 2)
  {
    // A signed permutation (mirrors included) or a rotation about one axis.
    const std::uint8_t b = in.Next();
    if (b & 1)
    {
      const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
        { 2, 1, 0 } };
      const int* perm = perms[(b >> 1) % 6];
      std::fill(direction, direction + 9, 0.0);
      for (int r = 0; r < 3; ++r)
      {
        direction[3 * r + perm[r]] = (b >> (4 + r)) & 1 ? -1.0 : 1.0;
      }
    }
    else
    {
      const double angle = (b >> 1) * 0.1;
      const int axis = (b >> 6) % 3, u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::fill(direction, direction + 9, 0.0);
      direction[3 * axis + axis] = 1;
      direction[3 * u + u] = std::cos(angle);
      direction[3 * u + v] = -std::sin(angle);
      direction[3 * v + u] = std::sin(angle);
      direction[3 * v + v] = std::cos(angle);
    }
    image->SetDirectionMatrix(direction);
  }
  const char* typeNames[] = { "uint8", "int16", "int32", "int64", "float" };
  vtkSmartPointer<vtkDataArray> labels;
  switch (type)
  {
    case 0:
      labels = MakeLabels<std::uint8_t>(in, c);
      break;
    case 1:
      labels = MakeLabels<std::int16_t>(in, c);
      break;
    case 2:
      labels = MakeLabels<std::int32_t>(in, c);
      break;
    case 3:
      labels = MakeLabels<long long>(in, c);
      break;
    default:
      labels = MakeLabels<float>(in, c);
      break;
  }
  image->GetPointData()->SetScalars(labels);

  vtkNew<vtkMultiMaterialMarchingCubes> filter;
  filter->SetInputData(image);
  const std::uint8_t props = in.Next();
  const std::vector<long long> present(c.Present.begin(), c.Present.end());
  auto pick = [&](std::uint8_t b) -> long long
  {
    return b < 220 && !present.empty() ? present[b % present.size()]
                                       : static_cast<long long>(b % 12) - 2;
  };
  long long background = 0;
  if (props & 1)
  {
    background = pick(in.Next());
  }
  filter->SetBackgroundLabel(background);
  const bool close = !(props & 2);
  filter->SetCloseBoundary(close);
  std::string text = std::string(typeNames[type]) + " dims " + std::to_string(c.Dims[0]) + "x" +
    std::to_string(c.Dims[1]) + "x" + std::to_string(c.Dims[2]) + " background " +
    std::to_string(background) + (close ? " closed" : " open") + " priority";
  const int priorities = (props >> 2) & 3;
  for (int i = 0; i < priorities; ++i)
  {
    const long long label = pick(in.Next());
    filter->SetPriorityLabel(i, label);
    text += " " + std::to_string(label);
  }
  std::set<long long> selected;
  const int selections = (props >> 4) & 3;
  text += " selected";
  for (int i = 0; i < selections; ++i)
  {
    const long long label = pick(in.Next());
    filter->SetSelectedLabel(i, label);
    selected.insert(label);
    text += " " + std::to_string(label);
  }
  // With the default precision rotated images get double points: float rounding made
  // nearly coplanar triangles cross (regressions/FuzzFilterChain/rotated-box-*).
  if (props & 64)
  {
    filter->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  }
  const bool compareSequential = props & 128;
  text += " labels";
  for (long long v : present)
  {
    text += " " + std::to_string(v);
  }
  c.Text = text;

  quiet->Errors = 0;
  filter->Update();
  vtkPolyData* output = filter->GetOutput();
  const int flatAxes = (c.Dims[0] == 1) + (c.Dims[1] == 1) + (c.Dims[2] == 1);
  const bool failed = filter->GetErrorCode() != 0 || quiet->Errors > 0;
  // BoundaryLabels has the label type, so the background must be one of its values.
  const long long lowest[] = { 0, -32768, INT32_MIN, INT64_MIN, -16777216 };
  const long long highest[] = { 255, 32767, INT32_MAX, INT64_MAX, 16777216 };
  const bool backgroundFits = background >= lowest[type] && background <= highest[type];
  const bool mustFail = c.NonIntegral || flatAxes > 1 || !backgroundFits;
  if (failed || mustFail)
  {
    if (!failed)
    {
      Fail("bad input accepted without an error", c.Text);
    }
    if (!mustFail)
    {
      Fail("valid input refused", c.Text);
    }
    if (output->GetNumberOfPoints() != 0 || output->GetNumberOfCells() != 0)
    {
      Fail("error with a non-empty output", c.Text);
    }
    return 0;
  }

  mmtest::InvariantOptions options;
  options.expectClosed = close;
  if (flatAxes == 1)
  {
    const int flat = c.Dims[0] == 1 ? 0 : (c.Dims[1] == 1 ? 1 : 2);
    for (int r = 0; r < 3; ++r)
    {
      options.planeNormal[r] = direction[3 * r + flat];
    }
  }
  const mmtest::InvariantReport report = mmtest::CheckInvariants(output, background, options);
  if (!report.ok())
  {
    Fail("invariants: " + mmtest::Describe(report), c.Text);
  }
  if (flatAxes == 0 && output->GetNumberOfLines() != 0)
  {
    Fail("lines in a 3D output", c.Text);
  }
  if (flatAxes == 1 && output->GetNumberOfPolys() != 0)
  {
    Fail("triangles in a 2D output", c.Text);
  }

  // The materials in the output: present (or the background), selected when a selection
  // is set, and with closed boundaries every present material other than the background.
  const std::set<long long> materials = mmtest::MaterialsOf(output);
  std::set<long long> expected;
  for (long long v : present)
  {
    const bool kept = selected.empty() || selected.count(v);
    if (v != background && kept)
    {
      expected.insert(v);
    }
  }
  for (long long m : materials)
  {
    if (m != background && !expected.count(m))
    {
      Fail("label " + std::to_string(m) + " in the output is not an extracted label", c.Text);
    }
  }
  if (close)
  {
    for (long long m : expected)
    {
      if (!materials.count(m))
      {
        Fail("label " + std::to_string(m) + " has no surface", c.Text);
      }
    }
  }

  if (compareSequential)
  {
    // Thread independence: the same output from the sequential backend.
    const Output threaded = Snapshot(output);
    vtkNew<vtkMultiMaterialMarchingCubes> again;
    again->SetInputData(image);
    again->SetBackgroundLabel(background);
    again->SetCloseBoundary(close);
    for (int i = 0; i < filter->GetNumberOfPriorityLabels(); ++i)
    {
      again->SetPriorityLabel(i, filter->GetPriorityLabel(i));
    }
    for (int i = 0; i < filter->GetNumberOfSelectedLabels(); ++i)
    {
      again->SetSelectedLabel(i, filter->GetSelectedLabel(i));
    }
    again->SetOutputPointsPrecision(filter->GetOutputPointsPrecision());
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config(std::string("Sequential")), [&] { again->Update(); });
    const Output sequential = Snapshot(again->GetOutput());
    if (threaded.Points != sequential.Points || threaded.Cells != sequential.Cells ||
      threaded.Labels != sequential.Labels)
    {
      Fail("output differs with the sequential backend", c.Text);
    }
  }

  const vtkSmartPointer<vtkPolyData> surface =
    SmoothAndCheck(output, in, c, { background, options, spacing, compareSequential, quiet });
  DecimateAndCheck(surface, in, c, { background, options, spacing, compareSequential, quiet });
  return 0;
}
