// The bad-input matrix of vtkMultiMaterialMarchingCubes and of the surface filters
// (vtkMultiMaterialSmooth, vtkMultiMaterialDecimate): every degenerate, extreme or malformed input
// either gives an output that keeps the contract of Documentation/Conventions.md or a clear
// error (an ErrorEvent, RequestData failing, an empty output), never a crash or hang.
#include "BaselineCompare.h"
#include "MeshChecks.h"
#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCharArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkLongArray.h>
#include <vtkLongLongArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkShortArray.h>
#include <vtkSignedCharArray.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt16Array.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkTypeInt8Array.h>
#include <vtkTypeUInt16Array.h>
#include <vtkTypeUInt32Array.h>
#include <vtkTypeUInt64Array.h>
#include <vtkTypeUInt8Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>
#include <vtkUnsignedLongArray.h>
#include <vtkUnsignedLongLongArray.h>
#include <vtkUnsignedShortArray.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace
{
// Seconds a single filter run may take; the matrix is about "never hangs".
constexpr double TimeBound = 5.0;

struct Outcome
{
  bool Succeeded = false; // the executive's Update(): false when RequestData returned 0
  int FilterErrors = 0;   // ErrorEvents of the filter
  std::vector<std::string> Messages;
  double Seconds = 0.0;
  int NumberOfMaterials = 0;
  vtkSmartPointer<vtkPolyData> Mesh;
};

// Runs `filter` on its input, watching its errors and time.
Outcome RunFilter(vtkAlgorithm* filter)
{
  Outcome outcome;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&outcome);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void* callData)
    {
      auto* seen = static_cast<Outcome*>(clientData);
      ++seen->FilterErrors;
      seen->Messages.emplace_back(callData ? static_cast<const char*>(callData) : "");
    });
  filter->AddObserver(vtkCommand::ErrorEvent, onError);
  const auto start = std::chrono::steady_clock::now();
  outcome.Succeeded = filter->GetExecutive()->Update() != 0;
  outcome.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.Mesh = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0));
  return outcome;
}

using Configure = std::function<void(vtkMultiMaterialMarchingCubes*)>;

Outcome Extract(vtkImageData* image, const Configure& configure = {})
{
  vtkNew<vtkMultiMaterialMarchingCubes> filter;
  filter->SetInputData(image);
  if (configure)
  {
    configure(filter);
  }
  Outcome outcome = RunFilter(filter);
  outcome.NumberOfMaterials = filter->GetNumberOfMaterials();
  return outcome;
}

std::string MessagesOf(const Outcome& outcome)
{
  std::string text;
  for (const std::string& message : outcome.Messages)
  {
    text += message + "\n";
  }
  return text;
}

// A clear error: observed, RequestData failed, nothing in the output.
void ExpectError(const Outcome& outcome)
{
  EXPECT_GE(outcome.FilterErrors, 1);
  EXPECT_FALSE(outcome.Succeeded);
  ASSERT_TRUE(outcome.Mesh);
  EXPECT_EQ(outcome.Mesh->GetNumberOfPoints(), 0);
  EXPECT_EQ(outcome.Mesh->GetNumberOfCells(), 0);
  EXPECT_LT(outcome.Seconds, TimeBound);
}

template <typename Value>
void InsertLabels(const Value* values, vtkIdType count, std::set<long long>& labels)
{
  for (vtkIdType i = 0; i < count; ++i)
  {
    labels.insert(static_cast<long long>(values[i]));
  }
}

// The labels of BoundaryLabels read in their own type: MaterialsOf goes through double,
// which cannot tell 64-bit extremes apart.
std::set<long long> ExactMaterialsOf(vtkPolyData* mesh)
{
  std::set<long long> materials;
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  if (!labels)
  {
    return materials;
  }
  const vtkIdType count = 2 * labels->GetNumberOfTuples();
  switch (labels->GetDataType())
  {
    vtkTemplateMacro(
      InsertLabels(static_cast<const VTK_TT*>(labels->GetVoidPointer(0)), count, materials));
  }
  return materials;
}

// A correct result: no error, the invariants, and exactly the expected materials.
void ExpectContract(const Outcome& outcome, long long background,
  const std::set<long long>& materials, const mmtest::InvariantOptions& options = {},
  double timeBound = TimeBound)
{
  EXPECT_TRUE(outcome.Succeeded);
  EXPECT_EQ(outcome.FilterErrors, 0) << MessagesOf(outcome);
  EXPECT_LT(outcome.Seconds, timeBound);
  ASSERT_TRUE(outcome.Mesh);
  const mmtest::InvariantReport report = mmtest::CheckInvariants(outcome.Mesh, background, options);
  EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
  EXPECT_EQ(ExactMaterialsOf(outcome.Mesh), materials);
}

template <typename ArrayType>
vtkSmartPointer<vtkImageData> MakeImage(int nx, int ny, int nz,
  const std::function<typename ArrayType::ValueType(int, int, int)>& labelAt)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  auto values = vtkSmartPointer<ArrayType>::New();
  values->SetName("labels");
  values->SetNumberOfValues(static_cast<vtkIdType>(nx) * ny * nz);
  vtkIdType id = 0;
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        values->SetValue(id++, labelAt(i, j, k));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkImageData> Uniform(int nx, int ny, int nz, int label)
{
  return MakeImage<vtkIntArray>(nx, ny, nz, [label](int, int, int) { return label; });
}

// Two touching boxes (labels a, b) and a separate one (label c) in a background of 0:
// interfaces with the background and between two materials, none on the image border.
template <typename ArrayType>
vtkSmartPointer<vtkImageData> ThreeBoxes(typename ArrayType::ValueType a,
  typename ArrayType::ValueType b, typename ArrayType::ValueType c,
  typename ArrayType::ValueType background = 0)
{
  using Value = typename ArrayType::ValueType;
  return MakeImage<ArrayType>(9, 8, 7,
    [=](int i, int j, int k) -> Value
    {
      const bool core = j >= 1 && j <= 3 && k >= 1 && k <= 3;
      if (core && i >= 1 && i <= 3)
      {
        return a;
      }
      if (core && i >= 4 && i <= 6)
      {
        return b;
      }
      if (i == 6 && j == 6 && k == 5)
      {
        return c;
      }
      return background;
    });
}

class BadInput : public ::testing::Test
{
protected:
  mmtest::SilencedErrors Quiet;
};

// ---- Shape ---------------------------------------------------------------------------

TEST_F(BadInput, EmptyImage)
{
  // No points at all, with and without an (empty) label array.
  auto bare = vtkSmartPointer<vtkImageData>::New();
  bare->SetDimensions(0, 0, 0);
  auto withScalars = vtkSmartPointer<vtkImageData>::New();
  withScalars->SetDimensions(0, 0, 0);
  vtkNew<vtkIntArray> none;
  withScalars->GetPointData()->SetScalars(none);
  auto never = vtkSmartPointer<vtkImageData>::New(); // extent never set: (0,-1,0,-1,0,-1)
  for (vtkImageData* image : { bare.Get(), withScalars.Get(), never.Get() })
  {
    ExpectError(Extract(image));
  }
}

TEST_F(BadInput, SinglePoint)
{
  // 1x1x1 has no cube and no square: not a 2D or 3D image.
  for (const int label : { 0, 5 })
  {
    SCOPED_TRACE(label);
    ExpectError(Extract(Uniform(1, 1, 1, label)));
  }
}

TEST_F(BadInput, OneLine)
{
  // Two flat axes is 1D, which M3C does not mesh.
  ExpectError(Extract(Uniform(1, 1, 9, 1)));
  ExpectError(Extract(Uniform(9, 1, 1, 1)));
}

TEST_F(BadInput, OneSliceAlongEachAxis)
{
  for (int flat = 0; flat < 3; ++flat)
  {
    SCOPED_TRACE("flat axis " + std::to_string(flat));
    int dims[3] = { 11, 10, 9 };
    dims[flat] = 1;
    // (u, v) the two other axes: a disc of 1 with a notch of 2, and a 2 on the border.
    auto image = MakeImage<vtkTypeUInt8Array>(dims[0], dims[1], dims[2],
      [flat](int i, int j, int k) -> std::uint8_t
      {
        const int ijk[3] = { i, j, k };
        const int u = ijk[(flat + 1) % 3], v = ijk[(flat + 2) % 3];
        if (u == 0)
        {
          return 2;
        }
        const int du = u - 4, dv = v - 4;
        if (du * du + dv * dv <= 6)
        {
          return du > 0 && dv > 0 ? 2 : 1;
        }
        return 0;
      });
    mmtest::InvariantOptions options;
    options.planeNormal[0] = options.planeNormal[1] = options.planeNormal[2] = 0.0;
    options.planeNormal[flat] = 1.0;
    const Outcome outcome = Extract(image);
    ExpectContract(outcome, 0, { 0, 1, 2 }, options);
    EXPECT_EQ(outcome.Mesh->GetNumberOfLines(), outcome.Mesh->GetNumberOfCells());
    EXPECT_GT(outcome.Mesh->GetNumberOfLines(), 0);

    // One material over the whole slice: a closed rectangle, or nothing without closing.
    const Outcome filled = Extract(Uniform(dims[0], dims[1], dims[2], 4));
    ExpectContract(filled, 0, { 0, 4 }, options);
    EXPECT_GT(filled.Mesh->GetNumberOfLines(), 0);
    const Outcome open =
      Extract(Uniform(dims[0], dims[1], dims[2], 4), [](auto* f) { f->CloseBoundaryOff(); });
    ExpectContract(open, 0, {}, options);
    EXPECT_EQ(open.Mesh->GetNumberOfCells(), 0);
  }
}

TEST_F(BadInput, TwoPointsThick)
{
  // The thinnest 3D images: one layer of cubes along an axis.
  for (int thin = 0; thin < 3; ++thin)
  {
    SCOPED_TRACE("thin axis " + std::to_string(thin));
    int dims[3] = { 6, 5, 4 };
    dims[thin] = 2;
    auto image = MakeImage<vtkTypeInt16Array>(dims[0], dims[1], dims[2],
      [](int i, int j, int k) -> std::int16_t
      { return static_cast<std::int16_t>((i + j + k) % 3); });
    ExpectContract(Extract(image), 0, { 0, 1, 2 });
  }
}

TEST_F(BadInput, AllBackground)
{
  for (const bool close : { true, false })
  {
    SCOPED_TRACE(close ? "closed boundary" : "open boundary");
    const Outcome outcome =
      Extract(Uniform(6, 7, 8, 0), [close](auto* f) { f->SetCloseBoundary(close); });
    ExpectContract(outcome, 0, {});
    EXPECT_EQ(outcome.Mesh->GetNumberOfPoints(), 0);
    EXPECT_EQ(outcome.Mesh->GetNumberOfCells(), 0);
    EXPECT_EQ(outcome.NumberOfMaterials, 1);
  }
  // The same with a background other than 0.
  const Outcome other = Extract(Uniform(5, 5, 5, -7), [](auto* f) { f->SetBackgroundLabel(-7); });
  ExpectContract(other, -7, {});
  EXPECT_EQ(other.Mesh->GetNumberOfCells(), 0);
}

TEST_F(BadInput, OneMaterialFillsTheVolume)
{
  const Outcome closed = Extract(Uniform(5, 6, 7, 3));
  const mmtest::InvariantReport report = mmtest::CheckInvariants(closed.Mesh, 0);
  ExpectContract(closed, 0, { 0, 3 });
  // A box half a voxel outside the grid points, its edges and corners chamfered: a little
  // less than the 5 x 6 x 7 voxel volume.
  ASSERT_EQ(report.materials.size(), 1u);
  EXPECT_EQ(report.materials[0].label, 3);
  EXPECT_LT(report.materials[0].volume, 5.0 * 6.0 * 7.0);
  EXPECT_GT(report.materials[0].volume, 0.9 * 5.0 * 6.0 * 7.0);

  const Outcome open = Extract(Uniform(5, 6, 7, 3), [](auto* f) { f->CloseBoundaryOff(); });
  ExpectContract(open, 0, {});
  EXPECT_EQ(open.Mesh->GetNumberOfCells(), 0);
  EXPECT_EQ(open.Mesh->GetNumberOfPoints(), 0);
}

TEST_F(BadInput, LabelArrayOfTheWrongLength)
{
  auto image = Uniform(4, 4, 4, 1);
  image->GetPointData()->GetScalars()->SetNumberOfTuples(10);
  ExpectError(Extract(image));
}

// ---- Label values and types ----------------------------------------------------------

template <typename ArrayType>
void CheckExtremes(typename ArrayType::ValueType low, typename ArrayType::ValueType high,
  typename ArrayType::ValueType other)
{
  SCOPED_TRACE(vtkSmartPointer<ArrayType>::New()->GetDataTypeAsString());
  const Outcome outcome = Extract(ThreeBoxes<ArrayType>(low, high, other));
  ExpectContract(outcome, 0,
    { 0, static_cast<long long>(low), static_cast<long long>(high),
      static_cast<long long>(other) });
  vtkDataArray* labels = outcome.Mesh->GetCellData()->GetArray("BoundaryLabels");
  ASSERT_NE(labels, nullptr);
  // The input's value type (vtkIdType comes back as its underlying long long).
  using Value = typename ArrayType::ValueType;
  EXPECT_EQ(
    labels->GetDataType(), vtkSmartPointer<vtkAOSDataArrayTemplate<Value>>::New()->GetDataType());
}

template <typename ArrayType>
void CheckTypeLimits()
{
  using Value = typename ArrayType::ValueType;
  using Limits = std::numeric_limits<Value>;
  // Unsigned types cannot go below the background 0.
  const Value low = Limits::is_signed ? Limits::lowest() : Value(Limits::max() - 1);
  CheckExtremes<ArrayType>(low, Limits::max(), Value(1));
}

TEST_F(BadInput, EveryIntegerTypeAtItsLimits)
{
  CheckTypeLimits<vtkCharArray>();
  CheckTypeLimits<vtkSignedCharArray>();
  CheckTypeLimits<vtkUnsignedCharArray>();
  CheckTypeLimits<vtkShortArray>();
  CheckTypeLimits<vtkUnsignedShortArray>();
  CheckTypeLimits<vtkIntArray>();
  CheckTypeLimits<vtkUnsignedIntArray>();
  // 64 bits: the extremes a long long holds (INT64_MIN itself has its own test).
  const long long int64Low = std::numeric_limits<long long>::min() + 1;
  const long long int64High = std::numeric_limits<long long>::max();
  CheckExtremes<vtkTypeInt64Array>(int64Low, int64High, 1);
  CheckExtremes<vtkLongLongArray>(int64Low, int64High, -1);
  CheckExtremes<vtkLongArray>(int64Low, int64High, 2);
  CheckExtremes<vtkIdTypeArray>(int64Low, int64High, 3);
  CheckExtremes<vtkTypeUInt64Array>(std::uint64_t(int64High) - 1, std::uint64_t(int64High), 1);
  CheckExtremes<vtkUnsignedLongLongArray>(1, std::uint64_t(int64High), 2);
  CheckExtremes<vtkUnsignedLongArray>(1, std::uint64_t(int64High), 2);
  // The fixed-width aliases, small and negative values.
  CheckExtremes<vtkTypeInt8Array>(-128, -1, 127);
  CheckExtremes<vtkTypeUInt8Array>(255, 254, 1);
  CheckExtremes<vtkTypeInt16Array>(-32768, 32767, -2);
  CheckExtremes<vtkTypeUInt16Array>(65535, 1, 2);
  CheckExtremes<vtkTypeInt32Array>(-2147483647 - 1, 2147483647, -5);
  CheckExtremes<vtkTypeUInt32Array>(4294967295u, 4294967294u, 7);
}

TEST_F(BadInput, Int64Minimum)
{
  // INT64_MIN is a valid long long label; it must work or fail clearly, never wrap.
  const long long lowest = std::numeric_limits<long long>::min();
  const Outcome outcome = Extract(ThreeBoxes<vtkTypeInt64Array>(lowest, 5, lowest + 1));
  if (outcome.Succeeded && outcome.FilterErrors == 0)
  {
    ExpectContract(outcome, 0, { 0, lowest, 5, lowest + 1 });
  }
  else
  {
    ExpectError(outcome);
  }
}

TEST_F(BadInput, UInt64AboveInt64MaxIsAnError)
{
  const std::uint64_t above = std::uint64_t(std::numeric_limits<long long>::max()) + 1;
  for (const std::uint64_t label : { above, std::numeric_limits<std::uint64_t>::max() })
  {
    SCOPED_TRACE(label);
    ExpectError(Extract(ThreeBoxes<vtkTypeUInt64Array>(1, label, 2)));
    ExpectError(Extract(ThreeBoxes<vtkUnsignedLongArray>(1, label, 2)));
    // Also when the value is the background around everything.
    ExpectError(Extract(ThreeBoxes<vtkTypeUInt64Array>(1, 2, 3, label)));
  }
}

TEST_F(BadInput, NegativeLabels)
{
  ExpectContract(Extract(ThreeBoxes<vtkTypeInt16Array>(-5, -1, 7)), 0, { -5, -1, 0, 7 });
  ExpectContract(
    Extract(ThreeBoxes<vtkTypeInt32Array>(-100000, -99999, -3)), 0, { -100000, -99999, -3, 0 });
}

TEST_F(BadInput, BackgroundLabelNotInTheImage)
{
  // Labels 1 and 2 fill the image; the background 0 exists only around it.
  auto image = MakeImage<vtkTypeUInt8Array>(
    6, 5, 4, [](int i, int, int) -> std::uint8_t { return i < 3 ? 1 : 2; });
  ExpectContract(Extract(image), 0, { 0, 1, 2 });
  ExpectContract(Extract(image, [](auto* f) { f->SetBackgroundLabel(42); }), 42, { 1, 2, 42 });
  // Without closing, only the 1|2 interface, open at the border.
  mmtest::InvariantOptions open;
  open.expectClosed = false;
  const Outcome unclosed = Extract(image, [](auto* f) { f->CloseBoundaryOff(); });
  ExpectContract(unclosed, 0, { 1, 2 }, open);
  EXPECT_GT(unclosed.Mesh->GetNumberOfCells(), 0);
}

TEST_F(BadInput, NegativeBackgroundLabel)
{
  // Signed labels: -1 is the background, 0 an ordinary material.
  const Outcome outcome =
    Extract(ThreeBoxes<vtkTypeInt8Array>(0, 3, 4, -1), [](auto* f) { f->SetBackgroundLabel(-1); });
  ExpectContract(outcome, -1, { -1, 0, 3, 4 });
  // A negative background around a signed image that does not hold it.
  ExpectContract(
    Extract(ThreeBoxes<vtkTypeInt16Array>(1, 2, 3), [](auto* f) { f->SetBackgroundLabel(-9); }), -9,
    { -9, 0, 1, 2, 3 });
}

TEST_F(BadInput, BackgroundNotRepresentableInTheLabelType)
{
  // An unsigned image with a negative background (or a background above the type's
  // range): BoundaryLabels has the input's type, so the background cannot be written
  // as itself. It must not come out as another label (-1 as 255 collides with label 255).
  const std::vector<std::pair<const char*, long long>> cases = { { "uint8, -1", -1 },
    { "uint8, 256", 256 }, { "uint8, 511", 511 } };
  for (const auto& entry : cases)
  {
    SCOPED_TRACE(entry.first);
    const long long background = entry.second;
    const Outcome outcome = Extract(ThreeBoxes<vtkTypeUInt8Array>(255, 1, 0),
      [background](auto* f) { f->SetBackgroundLabel(background); });
    if (outcome.Succeeded && outcome.FilterErrors == 0)
    {
      ExpectContract(outcome, background, { background, 0, 1, 255 });
    }
    else
    {
      ExpectError(outcome);
    }
  }
}

TEST_F(BadInput, FloatingPointLabels)
{
  // Integral values, including the largest each type holds exactly, are labels.
  CheckExtremes<vtkFloatArray>(-16777216.0f, 16777216.0f, 3.0f);
  CheckExtremes<vtkDoubleArray>(-9223372036854774784.0, 9223372036854774784.0, -2.0);
  // Non-integral, NaN, infinite and out-of-range values are not.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : { 0.5, -2.25, 1e-9, nan, inf, -inf, 1e19, -1e300 })
  {
    SCOPED_TRACE(bad);
    ExpectError(Extract(ThreeBoxes<vtkDoubleArray>(1.0, bad, 2.0)));
    ExpectError(Extract(ThreeBoxes<vtkFloatArray>(1.0f, static_cast<float>(bad), 2.0f)));
    // As the value of a whole run (every point but one), so no run skipping hides it.
    ExpectError(Extract(ThreeBoxes<vtkDoubleArray>(1.0, 2.0, 3.0, bad)));
  }
  // One bad value among many good ones, at the very last point.
  auto last = MakeImage<vtkFloatArray>(
    7, 6, 5, [](int i, int j, int k) { return i == 6 && j == 5 && k == 4 ? 2.5f : 1.0f; });
  ExpectError(Extract(last));
}

TEST_F(BadInput, NoScalars)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(4, 5, 6);
  ExpectError(Extract(image));
  // An array that is not the active scalars is not picked by default.
  vtkNew<vtkIntArray> unnamedRole;
  unnamedRole->SetName("labels");
  unnamedRole->SetNumberOfValues(4 * 5 * 6);
  unnamedRole->Fill(1);
  image->GetPointData()->AddArray(unnamedRole);
  ExpectError(Extract(image));
}

TEST_F(BadInput, MultiComponentScalars)
{
  for (const int components : { 2, 3, 4 })
  {
    SCOPED_TRACE(components);
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(4, 4, 4);
    vtkNew<vtkUnsignedCharArray> rgb;
    rgb->SetNumberOfComponents(components);
    rgb->SetNumberOfTuples(64);
    rgb->Fill(1);
    image->GetPointData()->SetScalars(rgb);
    ExpectError(Extract(image));
  }
}

TEST_F(BadInput, SelectedArray)
{
  auto image = ThreeBoxes<vtkTypeInt32Array>(1, 2, 3);
  // Active scalars that are no labels, and the labels under another name.
  vtkNew<vtkDoubleArray> junk;
  junk->SetName("junk");
  junk->SetNumberOfValues(image->GetNumberOfPoints());
  junk->Fill(0.5);
  vtkSmartPointer<vtkDataArray> labels = image->GetPointData()->GetScalars();
  labels->SetName("tissue");
  image->GetPointData()->SetScalars(junk);
  image->GetPointData()->AddArray(labels);

  ExpectError(Extract(image));
  ExpectContract(
    Extract(image,
      [](auto* f)
      { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "tissue"); }),
    0, { 0, 1, 2, 3 });
  ExpectError(Extract(image,
    [](auto* f)
    { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "missing"); }));
  // An empty name, as ParaView sets it when the filter is made before the input has
  // arrays, means the active scalars: here the junk, which gives an error.
  ExpectError(Extract(image,
    [](auto* f)
    { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, ""); }));
  // A cell array of the right name is not a point label array.
  ExpectError(Extract(image,
    [](auto* f)
    { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "tissue"); }));
}

// An empty array name means the active scalars: the same surface as by default.
TEST_F(BadInput, EmptyArrayNameMeansTheActiveScalars)
{
  auto image = ThreeBoxes<vtkTypeInt32Array>(1, 2, 3);
  const auto byDefault = Extract(image);
  const auto unnamed = Extract(image,
    [](auto* f)
    { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, ""); });
  ExpectContract(unnamed, 0, { 0, 1, 2, 3 });
  EXPECT_EQ(
    mmtest::CompareMeshes(unnamed.Mesh, byDefault.Mesh, 0.0, { "BoundaryLabels" }, { "NodeType" }),
    "");
}

// ---- Many materials ------------------------------------------------------------------

// Every point its own label (plus an offset, modulo `distinct`): the densest case, every
// cube holds eight materials. Fragmented on purpose: meshed with AllowFragmentedLabels.
vtkSmartPointer<vtkImageData> Confetti(int n, int distinct)
{
  return MakeImage<vtkTypeInt32Array>(n, n, n,
    [n, distinct](int i, int j, int k)
    {
      // A permutation of the point index spreads equal labels apart.
      const long long index = (static_cast<long long>(k) * n + j) * n + i;
      return static_cast<int>((index * 7919) % distinct) + 1;
    });
}

void CheckManyMaterials(int n, int distinct, bool checkIntersections, double timeBound)
{
  SCOPED_TRACE(std::to_string(distinct) + " labels in " + std::to_string(n) + "^3");
  const Outcome outcome =
    Extract(Confetti(n, distinct), [](auto* filter) { filter->AllowFragmentedLabelsOn(); });
  mmtest::InvariantOptions options;
  options.checkIntersections = checkIntersections;
  std::set<long long> expected{ 0 };
  for (int label = 1; label <= distinct; ++label)
  {
    expected.insert(label);
  }
  ExpectContract(outcome, 0, expected, options, timeBound);
  EXPECT_EQ(outcome.NumberOfMaterials, distinct + 1);
}

TEST_F(BadInput, ManyMaterials)
{
  // 8-bit material indices up to 256 materials, 16-bit up to 65536, 32-bit beyond; the
  // counts include the background.
  CheckManyMaterials(20, 255, true, TimeBound);
  CheckManyMaterials(20, 256, true, TimeBound);
  CheckManyMaterials(20, 384, true, TimeBound);
  CheckManyMaterials(30, 10000, true, TimeBound);
}

TEST_F(BadInput, MaterialIndexWidthBoundaries)
{
  CheckManyMaterials(41, 65535, false, 3 * TimeBound);
  CheckManyMaterials(41, 65536, false, 3 * TimeBound);
  CheckManyMaterials(42, 70000, false, 3 * TimeBound);
}

// ---- Label lists -----------------------------------------------------------------------

TEST_F(BadInput, PriorityListNamingAbsentLabels)
{
  auto image = ThreeBoxes<vtkTypeInt16Array>(1, 2, 3);
  const Outcome plain = Extract(image);
  ExpectContract(plain, 0, { 0, 1, 2, 3 });
  // Absent labels in front of, between and after present ones change nothing.
  const Outcome absent = Extract(image,
    [](auto* f)
    {
      f->SetPriorityLabel(0, 99);
      f->SetPriorityLabel(1, -4);
      f->SetPriorityLabel(2, std::numeric_limits<long long>::max());
      f->SetPriorityLabel(3, std::numeric_limits<long long>::min());
    });
  ExpectContract(absent, 0, { 0, 1, 2, 3 });
  EXPECT_EQ(absent.Mesh->GetNumberOfPoints(), plain.Mesh->GetNumberOfPoints());
  EXPECT_EQ(absent.Mesh->GetNumberOfCells(), plain.Mesh->GetNumberOfCells());
  // Duplicates and the background in the list.
  const Outcome odd = Extract(image,
    [](auto* f)
    {
      f->SetPriorityLabel(0, 2);
      f->SetPriorityLabel(1, 2);
      f->SetPriorityLabel(2, 0);
      f->SetPriorityLabel(3, 1);
    });
  ExpectContract(odd, 0, { 0, 1, 2, 3 });
  // A list grown with gaps holds zeros (the background here).
  const Outcome gaps = Extract(image, [](auto* f) { f->SetPriorityLabel(5, 3); });
  ExpectContract(gaps, 0, { 0, 1, 2, 3 });
}

TEST_F(BadInput, SelectedLabelsNamingAbsentLabels)
{
  auto image = ThreeBoxes<vtkTypeInt16Array>(1, 2, 3);
  // Only absent labels: everything is background, an empty valid output, no error.
  const Outcome none = Extract(image,
    [](auto* f)
    {
      f->SetSelectedLabel(0, 7);
      f->SetSelectedLabel(1, -7);
    });
  ExpectContract(none, 0, {});
  EXPECT_EQ(none.Mesh->GetNumberOfPoints(), 0);
  EXPECT_EQ(none.Mesh->GetNumberOfCells(), 0);
  EXPECT_EQ(none.NumberOfMaterials, 1);
  // A present label among absent ones is meshed alone.
  ExpectContract(Extract(image,
                   [](auto* f)
                   {
                     f->SetSelectedLabel(0, 7);
                     f->SetSelectedLabel(1, 2);
                   }),
    0, { 0, 2 });
  // Selecting only the background is selecting nothing.
  ExpectContract(Extract(image, [](auto* f) { f->SetSelectedLabel(0, 0); }), 0, {});
}

// ---- Geometry --------------------------------------------------------------------------

TEST_F(BadInput, DegenerateGeometry)
{
  // A zero or non-finite spacing, a singular direction matrix or a non-finite origin
  // collapses or poisons every point: degenerate cells, which the contract forbids. The
  // filter must refuse rather than emit them.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::function<void(vtkImageData*)>> breakers = {
    [](vtkImageData* image) { image->SetSpacing(1.0, 0.0, 1.0); },
    [=](vtkImageData* image) { image->SetSpacing(1.0, 1.0, nan); },
    [=](vtkImageData* image) { image->SetSpacing(inf, 1.0, 1.0); },
    [=](vtkImageData* image) { image->SetOrigin(0.0, nan, 0.0); },
    [](vtkImageData* image) { image->SetDirectionMatrix(1, 0, 0, 1, 0, 0, 0, 0, 1); },
  };
  for (std::size_t c = 0; c < breakers.size(); ++c)
  {
    SCOPED_TRACE("case " + std::to_string(c));
    auto image = ThreeBoxes<vtkTypeUInt8Array>(1, 2, 3);
    breakers[c](image);
    const Outcome outcome = Extract(image);
    if (outcome.Succeeded && outcome.FilterErrors == 0)
    {
      ExpectContract(outcome, 0, { 0, 1, 2, 3 });
    }
    else
    {
      ExpectError(outcome);
    }
  }
}

TEST_F(BadInput, NegativeSpacing)
{
  // A mirrored grid is valid: the orientation follows the determinant.
  auto image = ThreeBoxes<vtkTypeUInt8Array>(1, 2, 3);
  image->SetSpacing(-1.0, 0.5, 2.0);
  ExpectContract(Extract(image), 0, { 0, 1, 2, 3 });
}

TEST_F(BadInput, ShiftedExtent)
{
  // An extent that does not start at 0, negative indices included.
  auto image = ThreeBoxes<vtkTypeUInt8Array>(1, 2, 3);
  image->SetExtent(-4, 4, 10, 17, -100, -94);
  ExpectContract(Extract(image), 0, { 0, 1, 2, 3 });
}

// ---- Surface filters -----------------------------------------------------------------

// A surface filter with its default settings.
struct SurfaceFilter
{
  std::string Name;
  std::function<vtkSmartPointer<vtkPolyDataAlgorithm>()> Make;
};

// Names the filter in test listings instead of dumping its bytes.
void PrintTo(const SurfaceFilter& filter, std::ostream* out)
{
  *out << filter.Name;
}

const std::vector<SurfaceFilter> SurfaceFilters{
  { "Smooth", [] { return vtkSmartPointer<vtkMultiMaterialSmooth>::New(); } },
  { "Decimate", [] { return vtkSmartPointer<vtkMultiMaterialDecimate>::New(); } },
};

class SurfaceBadInput
  : public BadInput
  , public ::testing::WithParamInterface<SurfaceFilter>
{
protected:
  Outcome Apply(
    vtkPolyData* input, const std::function<void(vtkPolyDataAlgorithm*)>& configure = {})
  {
    vtkSmartPointer<vtkPolyDataAlgorithm> filter = GetParam().Make();
    filter->SetInputData(input);
    if (configure)
    {
      configure(filter);
    }
    return RunFilter(filter);
  }
};

// A valid extractor output to break in various ways.
vtkSmartPointer<vtkPolyData> GoodSurface()
{
  auto image = ThreeBoxes<vtkTypeUInt8Array>(1, 2, 3);
  vtkNew<vtkMultiMaterialMarchingCubes> m3c;
  m3c->SetInputData(image);
  m3c->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(m3c->GetOutput());
  return surface;
}

TEST_P(SurfaceBadInput, GoodSurfaceKeepsTheContract)
{
  ExpectContract(Apply(GoodSurface()), 0, { 0, 1, 2, 3 });
}

TEST_P(SurfaceBadInput, EmptyInputGivesEmptyOutput)
{
  vtkNew<vtkPolyData> empty;
  const Outcome outcome = Apply(empty);
  EXPECT_TRUE(outcome.Succeeded);
  EXPECT_EQ(outcome.FilterErrors, 0) << MessagesOf(outcome);
  EXPECT_EQ(outcome.Mesh->GetNumberOfPoints(), 0);
}

TEST_P(SurfaceBadInput, MissingOrMalformedBoundaryLabels)
{
  auto missing = GoodSurface();
  missing->GetCellData()->RemoveArray("BoundaryLabels");
  ExpectError(Apply(missing));

  auto oneComponent = GoodSurface();
  vtkNew<vtkIntArray> single;
  single->SetName("BoundaryLabels");
  single->SetNumberOfValues(oneComponent->GetNumberOfCells());
  single->FillValue(1);
  oneComponent->GetCellData()->RemoveArray("BoundaryLabels");
  oneComponent->GetCellData()->AddArray(single);
  ExpectError(Apply(oneComponent));

  auto shortArray = GoodSurface();
  vtkNew<vtkIntArray> pairs;
  pairs->SetName("BoundaryLabels");
  pairs->SetNumberOfComponents(2);
  pairs->SetNumberOfTuples(3);
  pairs->FillValue(1);
  shortArray->GetCellData()->RemoveArray("BoundaryLabels");
  shortArray->GetCellData()->AddArray(pairs);
  ExpectError(Apply(shortArray));

  auto fractional = GoodSurface();
  vtkNew<vtkDoubleArray> halves;
  halves->SetName("BoundaryLabels");
  halves->SetNumberOfComponents(2);
  halves->SetNumberOfTuples(fractional->GetNumberOfCells());
  halves->FillValue(1.5);
  fractional->GetCellData()->RemoveArray("BoundaryLabels");
  fractional->GetCellData()->AddArray(halves);
  ExpectError(Apply(fractional));
}

TEST_P(SurfaceBadInput, CellsOtherThanTrianglesOrSegments)
{
  auto withQuad = GoodSurface();
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  withQuad->GetPolys()->InsertNextCell(4, quad);
  withQuad->GetCellData()->GetArray("BoundaryLabels")->InsertNextTuple2(1, 0);
  ExpectError(Apply(withQuad));

  auto withVertex = GoodSurface();
  vtkNew<vtkCellArray> vertices;
  const vtkIdType one[1] = { 0 };
  vertices->InsertNextCell(1, one);
  withVertex->SetVerts(vertices);
  ExpectError(Apply(withVertex));

  auto withPolyline = GoodSurface();
  vtkNew<vtkCellArray> lines;
  const vtkIdType three[3] = { 0, 1, 2 };
  lines->InsertNextCell(3, three);
  withPolyline->SetLines(lines);
  ExpectError(Apply(withPolyline));

  auto withStrip = GoodSurface();
  vtkNew<vtkCellArray> strips;
  const vtkIdType four[4] = { 0, 1, 2, 3 };
  strips->InsertNextCell(4, four);
  withStrip->SetStrips(strips);
  ExpectError(Apply(withStrip));
}

TEST_P(SurfaceBadInput, NotFinitePoints)
{
  auto surface = GoodSurface();
  surface->GetPoints()->SetPoint(0, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  ExpectError(Apply(surface));
  auto infinite = GoodSurface();
  infinite->GetPoints()->SetPoint(1, 0, std::numeric_limits<double>::infinity(), 0);
  ExpectError(Apply(infinite));
}

INSTANTIATE_TEST_SUITE_P(Filters, SurfaceBadInput, ::testing::ValuesIn(SurfaceFilters),
  [](const ::testing::TestParamInfo<SurfaceFilter>& info) { return info.param.Name; });

TEST_F(BadInput, SmoothingPropertiesOutOfRange)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::function<void(vtkMultiMaterialSmooth*)>> breakers{
    [](vtkMultiMaterialSmooth* s) { s->SetNumberOfIterations(-1); },
    [](vtkMultiMaterialSmooth* s)
    {
      s->SetSmoothingMethodToLaplacian();
      s->SetRelaxationFactor(0);
    },
    [](vtkMultiMaterialSmooth* s)
    {
      s->SetSmoothingMethodToLaplacian();
      s->SetRelaxationFactor(1.5);
    },
    [nan](vtkMultiMaterialSmooth* s)
    {
      s->SetSmoothingMethodToLaplacian();
      s->SetRelaxationFactor(nan);
    },
    [](vtkMultiMaterialSmooth* s) { s->SetPassBand(0); },
    [](vtkMultiMaterialSmooth* s) { s->SetPassBand(2); },
    [nan](vtkMultiMaterialSmooth* s) { s->SetPassBand(nan); },
    [](vtkMultiMaterialSmooth* s) { s->SetConstraintDistance(-1); },
    [nan](vtkMultiMaterialSmooth* s) { s->SetConstraintDistance(nan); },
  };
  for (std::size_t i = 0; i < breakers.size(); ++i)
  {
    vtkNew<vtkMultiMaterialSmooth> smooth;
    smooth->SetInputData(GoodSurface());
    breakers[i](smooth);
    SCOPED_TRACE("breaker " + std::to_string(i));
    ExpectError(RunFilter(smooth));
  }
  // The automatic constraint needs the voxel spacing of the extractor's field data.
  auto withoutSpacing = GoodSurface();
  withoutSpacing->GetFieldData()->RemoveArray("VoxelSpacing");
  vtkNew<vtkMultiMaterialSmooth> smooth;
  smooth->SetInputData(withoutSpacing);
  ExpectError(RunFilter(smooth));
  smooth->ConstrainMotionOff();
  ExpectContract(RunFilter(smooth), 0, { 0, 1, 2, 3 });
}
}
