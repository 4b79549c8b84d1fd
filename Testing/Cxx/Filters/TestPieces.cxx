// The filters on pieces of a distributed surface (Documentation/Pieces.md), on volumes
// and on planes: ghost cells of the extractor's blocks, and smoothing that moves every
// point of a piece as the run on the whole surface does, on one thread or two;
// decimation of pieces with locked seams, streamed and released.
#include "DecimationChecks.h"
#include "FilterChain.h"
#include "MeshChecks.h"
#include "PieceSeams.h"
#include "TestImages.h"
#include "vtkMultiMaterialDecimate.h"
#include "vtkMultiMaterialMarchingCubes.h"
#include "vtkMultiMaterialSmooth.h"

#include <vtkArrayCalculator.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetAttributes.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

namespace
{
using Position = std::array<double, 3>;
// A cell by the extractor's positions of its points (sorted) and its two labels.
using CellKey = std::pair<std::vector<Position>, std::array<long long, 2>>;

// The extractor's position of every point: the array "Original" where the pipeline
// computed it before smoothing, else the points themselves.
Position OriginalPosition(vtkPolyData* mesh, vtkIdType point)
{
  Position p;
  if (vtkDataArray* original = mesh->GetPointData()->GetArray("Original"))
  {
    original->GetTuple(point, p.data());
  }
  else
  {
    mesh->GetPoint(point, p.data());
  }
  return p;
}

// Triangles, or the segments of a plane.
vtkCellArray* CellsOf(vtkPolyData* mesh)
{
  return mesh->GetNumberOfPolys() > 0 ? mesh->GetPolys() : mesh->GetLines();
}

std::vector<CellKey> CellKeys(vtkPolyData* mesh, bool ghosts)
{
  std::vector<CellKey> keys;
  vtkDataArray* labels = mesh->GetCellData()->GetArray("BoundaryLabels");
  auto* ghost = vtkUnsignedCharArray::SafeDownCast(
    mesh->GetCellData()->GetAbstractArray(vtkDataSetAttributes::GhostArrayName()));
  vtkCellArray* cells = CellsOf(mesh);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
  {
    const bool isGhost = ghost && (ghost->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL);
    if (isGhost != ghosts)
    {
      continue;
    }
    cells->GetCellAtId(c, ids);
    CellKey key;
    for (vtkIdType v = 0; v < ids->GetNumberOfIds(); ++v)
    {
      key.first.push_back(OriginalPosition(mesh, ids->GetId(v)));
    }
    std::sort(key.first.begin(), key.first.end());
    key.second = { static_cast<long long>(labels->GetComponent(c, 0)),
      static_cast<long long>(labels->GetComponent(c, 1)) };
    keys.push_back(key);
  }
  return keys;
}

// Random labels on a rotated, anisotropic grid with an offset origin, so that the
// pieces' blocks are found from world coordinates the way real images need.
vtkSmartPointer<vtkImageData> RandomVolume(unsigned seed)
{
  const int dims[3] = { 24, 21, 64 };
  return mmtest::MakeImage<vtkTypeInt32Array>(
    dims, mmtest::RandomLabels(dims, 7, 0.05, seed), mmtest::Rotated(seed % 2 == 0));
}

// The same in one plane: the extractor's segments.
vtkSmartPointer<vtkImageData> RandomPlane(unsigned seed)
{
  const int dims[3] = { 61, 47, 1 };
  return mmtest::MakeImage<vtkTypeInt32Array>(
    dims, mmtest::RandomLabels(dims, 6, 0.05, seed), mmtest::Rotated(seed % 2 == 0));
}

// The extractor, then its positions kept as point data "Original", then the smoother.
struct SmoothingPipeline
{
  vtkNew<vtkMultiMaterialMarchingCubes> Extract;
  vtkNew<vtkArrayCalculator> KeepPositions;
  vtkNew<vtkMultiMaterialSmooth> Smooth;

  SmoothingPipeline(vtkImageData* image, int iterations)
  {
    this->Extract->SetInputData(image);
    this->KeepPositions->SetInputConnection(this->Extract->GetOutputPort());
    this->KeepPositions->AddCoordinateVectorVariable("p", 0, 1, 2);
    this->KeepPositions->SetFunction("p");
    this->KeepPositions->SetResultArrayName("Original");
    this->KeepPositions->SetResultArrayType(VTK_DOUBLE);
    this->Smooth->SetInputConnection(this->KeepPositions->GetOutputPort());
    this->Smooth->SetNumberOfIterations(iterations);
  }

  vtkSmartPointer<vtkPolyData> Run(int piece, int pieces)
  {
    this->Smooth->UpdatePiece(piece, pieces, 0);
    auto output = vtkSmartPointer<vtkPolyData>::New();
    output->DeepCopy(this->Smooth->GetOutput());
    return output;
  }
};

// Every piece's ghost cells are cells of the whole surface, every cell of it is owned by
// exactly one piece, and seam nodes keep their class.
void ExpectGhostCellsOfTheWholeSurface(vtkImageData* image)
{
  vtkNew<vtkMultiMaterialMarchingCubes> whole;
  whole->SetInputData(image);
  whole->Update();
  std::vector<CellKey> serial = CellKeys(whole->GetOutput(), false);
  std::sort(serial.begin(), serial.end());
  std::map<Position, int> serialTypes;
  vtkDataArray* types = whole->GetOutput()->GetPointData()->GetArray("NodeType");
  for (vtkIdType p = 0; p < whole->GetOutput()->GetNumberOfPoints(); ++p)
  {
    serialTypes[OriginalPosition(whole->GetOutput(), p)] = static_cast<int>(types->GetTuple1(p));
  }

  for (const int pieces : { 2, 3, 5 })
  {
    std::vector<CellKey> owned;
    for (int piece = 0; piece < pieces; ++piece)
    {
      vtkNew<vtkMultiMaterialMarchingCubes> m3c;
      m3c->SetInputData(image);
      m3c->UpdatePiece(piece, pieces, 2);
      vtkPolyData* part = m3c->GetOutput();
      ASSERT_NE(
        part->GetCellData()->GetAbstractArray(vtkDataSetAttributes::GhostArrayName()), nullptr);
      const std::vector<CellKey> own = CellKeys(part, false);
      const std::vector<CellKey> ghosts = CellKeys(part, true);
      EXPECT_GT(ghosts.size(), 0u) << pieces << " pieces";
      // Ghost cells are cells of the whole surface too.
      for (const CellKey& ghost : ghosts)
      {
        EXPECT_TRUE(std::binary_search(serial.begin(), serial.end(), ghost));
      }
      owned.insert(owned.end(), own.begin(), own.end());
      // With the neighbours' cells around them, the points of the piece's own cells (seam
      // nodes among them) get the class they have in the whole surface.
      vtkDataArray* partTypes = part->GetPointData()->GetArray("NodeType");
      auto* ghost = vtkUnsignedCharArray::SafeDownCast(
        part->GetCellData()->GetAbstractArray(vtkDataSetAttributes::GhostArrayName()));
      std::set<vtkIdType> ownPoints;
      vtkNew<vtkIdList> ids;
      for (vtkIdType c = 0; c < part->GetNumberOfCells(); ++c)
      {
        if (!(ghost->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL))
        {
          CellsOf(part)->GetCellAtId(c, ids);
          ownPoints.insert(ids->begin(), ids->end());
        }
      }
      for (const vtkIdType p : ownPoints)
      {
        const auto found = serialTypes.find(OriginalPosition(part, p));
        ASSERT_NE(found, serialTypes.end());
        EXPECT_EQ(found->second, static_cast<int>(partTypes->GetTuple1(p))) << pieces << " pieces";
      }
    }
    // Every cell of the whole surface is owned by exactly one piece.
    std::sort(owned.begin(), owned.end());
    EXPECT_EQ(owned, serial) << pieces << " pieces";
  }
}
}

TEST(Pieces, GhostCellsAreTheNeighboursCubesAndSeamNodesKeepTheirClass)
{
  for (const auto& image : { RandomVolume(21), RandomPlane(22) })
  {
    ExpectGhostCellsOfTheWholeSurface(image);
  }
}

TEST(Pieces, AReaderThatSplitsByPiecesItselfGivesExactlyTheBlock)
{
  // VTK's XML image reader cuts its own piece out of the requested extent when asked for
  // a piece: the extractor must ask it for its block alone.
  auto image = RandomVolume(3);
  const std::string file = ::testing::TempDir() + "pieces-random-volume.vti";
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(file.c_str());
  ASSERT_EQ(writer->Write(), 1);
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkMultiMaterialMarchingCubes> whole;
  whole->SetInputConnection(reader->GetOutputPort());
  whole->Update();
  std::vector<CellKey> serial = CellKeys(whole->GetOutput(), false);
  std::sort(serial.begin(), serial.end());
  for (const int ghostLevels : { 0, 3 })
  {
    for (const int pieces : { 2, 3 })
    {
      std::vector<CellKey> owned;
      for (int piece = 0; piece < pieces; ++piece)
      {
        vtkNew<vtkMultiMaterialMarchingCubes> m3c;
        m3c->SetInputConnection(reader->GetOutputPort());
        m3c->UpdatePiece(piece, pieces, ghostLevels);
        const std::vector<CellKey> own = CellKeys(m3c->GetOutput(), false);
        owned.insert(owned.end(), own.begin(), own.end());
      }
      std::sort(owned.begin(), owned.end());
      EXPECT_EQ(owned, serial) << pieces << " pieces, " << ghostLevels << " ghost levels";
    }
  }
}

TEST(Pieces, SmoothingAPieceMovesItsPointsAsTheWholeSurface)
{
  // Few enough that the ghost layers (Iterations + 8 voxels) leave part of the image out
  // of every piece.
  constexpr int Iterations = 8;
  for (const unsigned seed : { 5u, 6u, 7u })
  {
    auto image = seed < 7 ? RandomVolume(seed) : RandomPlane(seed);
    SmoothingPipeline serialPipeline(image, Iterations);
    const auto serial = serialPipeline.Run(0, 1);
    std::map<Position, Position> smoothed;
    for (vtkIdType p = 0; p < serial->GetNumberOfPoints(); ++p)
    {
      Position now;
      serial->GetPoint(p, now.data());
      smoothed[OriginalPosition(serial, p)] = now;
    }
    std::vector<CellKey> serialCells = CellKeys(serial, false);
    std::sort(serialCells.begin(), serialCells.end());
    ASSERT_GT(serialPipeline.Smooth->GetNumberOfPointsRestored() +
        serialPipeline.Smooth->GetNumberOfFoldsPrevented(),
      0)
      << "the guards should act somewhere, so that the test covers them";

    for (const int pieces : { 2, 3 })
    {
      std::vector<CellKey> cells;
      double worst = 0;
      for (int piece = 0; piece < pieces; ++piece)
      {
        // Pieces on one thread and on two, against the whole surface on the default
        // number: the threads must not change a bit either.
        vtkSMPTools::Initialize(1 + piece % 2);
        SmoothingPipeline pipeline(image, Iterations);
        const auto part = pipeline.Run(piece, pieces);
        vtkSMPTools::Initialize(0);
        EXPECT_LT(pipeline.Extract->GetOutput()->GetNumberOfCells(), serial->GetNumberOfCells())
          << "the piece with its ghost layers should not be the whole surface";
        EXPECT_EQ(
          part->GetCellData()->GetAbstractArray(vtkDataSetAttributes::GhostArrayName()), nullptr);
        for (vtkIdType p = 0; p < part->GetNumberOfPoints(); ++p)
        {
          const auto found = smoothed.find(OriginalPosition(part, p));
          ASSERT_NE(found, smoothed.end());
          Position now;
          part->GetPoint(p, now.data());
          for (int k = 0; k < 3; ++k)
          {
            worst = std::max(worst, std::fabs(now[k] - found->second[k]));
          }
        }
        const std::vector<CellKey> own = CellKeys(part, false);
        cells.insert(cells.end(), own.begin(), own.end());
      }
      // A piece reads its neighbours in the order the whole surface does: the same
      // arithmetic, so the same bits (the bound Documentation/Pieces.md states is 0).
      EXPECT_EQ(worst, 0.0) << pieces << " pieces, seed " << seed;
      std::sort(cells.begin(), cells.end());
      EXPECT_EQ(cells, serialCells) << pieces << " pieces, seed " << seed;
    }
  }
}

// The chain's smoothed surface, in one piece.
vtkSmartPointer<vtkPolyData> Smoothed(mmtest::FilterChain& chain)
{
  chain.Smooth->UpdatePiece(0, 1, 0);
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(chain.Smooth->GetOutput());
  return output;
}

// The chain decimated in `divisions` stream divisions of piece `piece` of `pieces`.
vtkSmartPointer<vtkPolyData> Decimated(
  mmtest::FilterChain& chain, int piece, int pieces, int divisions)
{
  chain.Decimate->SetNumberOfStreamDivisions(divisions);
  chain.Decimate->UpdatePiece(piece, pieces, 0);
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(chain.Decimate->GetOutput());
  return output;
}

// Streamed in divisions, each decimated inside its block with its seams locked, then
// joined and released: one surface that keeps everything decimation keeps, as far
// decimated as the whole surface is (within 2 points), whatever the number of divisions.
TEST(Pieces, StreamedDecimationGivesOneSurfaceAsFarDecimatedAsTheWhole)
{
  for (unsigned seed = 1; seed <= 2; ++seed)
  {
    auto image = RandomVolume(seed);
    mmtest::FilterChain pipeline(image, 10, 0.8);
    const auto smoothed = Smoothed(pipeline);
    const mmtest::DecimationReference reference(smoothed);
    const auto serial = Decimated(pipeline, 0, 1, 1);
    const double serialReduction = pipeline.Decimate->GetAchievedReduction();
    ASSERT_GT(serialReduction, 0.5);
    for (const int divisions : { 2, 3, 8 })
    {
      SCOPED_TRACE(std::to_string(divisions) + " divisions, seed " + std::to_string(seed));
      const auto streamed = Decimated(pipeline, 0, 1, divisions);
      EXPECT_EQ(mmtest::DecimationProblems(reference, streamed), "");
      const double achieved = pipeline.Decimate->GetAchievedReduction();
      EXPECT_NEAR(achieved,
        1.0 - double(streamed->GetNumberOfPolys()) / double(smoothed->GetNumberOfPolys()), 1e-12);
      EXPECT_NEAR(achieved, serialReduction, 0.02);
      EXPECT_LE(achieved, 0.8 + 0.002);
    }
    // The same triangles on one thread as on two.
    vtkSMPTools::Initialize(1);
    const auto oneThread = Decimated(pipeline, 0, 1, 3);
    vtkSMPTools::Initialize(0);
    EXPECT_EQ(CellKeys(oneThread, false), CellKeys(Decimated(pipeline, 0, 1, 3), false));
  }
}

// A plane's segments pass the decimator unchanged, in divisions as in one piece: the
// joined divisions are the smoothed segments.
TEST(Pieces, StreamedDecimationOfAPlaneGivesItsSegments)
{
  mmtest::FilterChain pipeline(RandomPlane(5), 10, 0.8);
  const auto smoothed = Smoothed(pipeline);
  ASSERT_GT(smoothed->GetNumberOfLines(), 100);
  for (const int divisions : { 2, 3 })
  {
    const auto streamed = Decimated(pipeline, 0, 1, divisions);
    EXPECT_EQ(streamed->GetNumberOfLines(), smoothed->GetNumberOfLines()) << divisions;
    // The joined divisions list their cells division by division: compare as sets.
    auto streamedKeys = CellKeys(streamed, false), smoothedKeys = CellKeys(smoothed, false);
    std::sort(streamedKeys.begin(), streamedKeys.end());
    std::sort(smoothedKeys.begin(), smoothedKeys.end());
    EXPECT_EQ(streamedKeys, smoothedKeys) << divisions;
    const auto report = mmtest::CheckInvariants(streamed, 0);
    EXPECT_TRUE(report.ok()) << mmtest::Describe(report);
  }
}

// MaximumError holds in pieces: each phase keeps half of it, and distances add.
TEST(Pieces, StreamedDecimationKeepsTheDistanceBound)
{
  auto image = RandomVolume(4);
  mmtest::FilterChain pipeline(image, 10, 0.8);
  const auto smoothed = Smoothed(pipeline);
  const double bound = 0.3;
  pipeline.Decimate->SetMaximumError(bound);
  const auto decimated = Decimated(pipeline, 0, 1, 3);
  // Half the bound per phase leaves fewer steps than the whole bound does: less goes.
  EXPECT_LT(decimated->GetNumberOfPolys(), 0.7 * smoothed->GetNumberOfPolys());
  EXPECT_LE(mmtest::SampledHausdorff(smoothed, decimated, 20000), bound);
  EXPECT_EQ(mmtest::DecimationProblems(mmtest::DecimationReference(smoothed), decimated), "");
}

// A piece asked for by a pipeline that streams the decimator's output itself is phase 1
// only: decimated inside its block, its seams exactly as smoothed, so the pieces joined
// are one surface that keeps the contract.
TEST(Pieces, APieceDecimatedAloneKeepsItsSeams)
{
  auto image = RandomVolume(3);
  mmtest::FilterChain pipeline(image, 10, 0.8);
  const auto smoothed = Smoothed(pipeline);
  const mmtest::DecimationReference reference(smoothed);
  for (const int pieces : { 2, 3 })
  {
    SCOPED_TRACE(std::to_string(pieces) + " pieces");
    std::vector<vtkSmartPointer<vtkPolyData>> decimated;
    std::vector<vtkPolyData*> parts;
    vtkIdType triangles = 0;
    for (int piece = 0; piece < pieces; ++piece)
    {
      decimated.push_back(Decimated(pipeline, piece, pieces, 1));
      parts.push_back(decimated.back());
      triangles += decimated.back()->GetNumberOfPolys();
      EXPECT_GT(pipeline.Decimate->GetAchievedReduction(), 0.3) << "piece " << piece;
    }
    const auto joined = m3c::JoinPieces(parts);
    EXPECT_EQ(joined->GetNumberOfPolys(), triangles);
    EXPECT_EQ(mmtest::DecimationProblems(reference, joined), "");
    EXPECT_LT(triangles, smoothed->GetNumberOfPolys() / 2);
  }
}
