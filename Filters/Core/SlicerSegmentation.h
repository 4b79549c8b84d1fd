// The segments of a 3D Slicer segmentation (.seg.nrrd): their names, colours and label
// values, read from the "Segment<N>_<Field>:=value" key/value pairs of the NRRD header
// (Documentation/LabelTables.md). Plain C++.
#ifndef m3c_SlicerSegmentation_h
#define m3c_SlicerSegmentation_h

#include "LabelTable.h"

#include <string>
#include <utility>
#include <vector>

namespace m3c
{
/// A NRRD header's key/value pairs, in the order of the header.
using NrrdKeyValues = std::vector<std::pair<std::string, std::string>>;

struct SlicerSegmentation
{
  /// Layer -> its segments as a label table (label value -> name and colour). A layer no
  /// segment names is absent.
  std::map<int, LabelTable> Layers;
  /// What is wrong with segments that were left out or lost their colour, one sentence
  /// each, naming the segment ("Segment3 ('Liver')").
  std::vector<std::string> Warnings;
};

/// True when the pairs hold any "Segment<N>_" key: the header is a Slicer segmentation's.
bool HasSlicerSegments(const NrrdKeyValues& keyValues);

/// The segments of the pairs, for an image with `layerCount` layers (components per
/// voxel). A segment's name is its Name, else its ID; its colour its Color (three numbers
/// from 0 to 1, opaque). Its layer is its Layer, else (as Slicer reads older files) 0 in an
/// image of one layer and the segment's index in one of several layers. A segment without
/// a LabelValue, or with a LabelValue or Layer that is not an integer, or with a layer the
/// image does not have, or with the label value of an earlier segment of its layer, is
/// left out with a warning; a colour that is not three numbers from 0 to 1 is dropped with
/// one (the segment is then grey).
SlicerSegmentation ParseSlicerSegmentation(const NrrdKeyValues& keyValues, int layerCount);

/// "layer 0: 'Liver' (1), 'Spleen' (2); layer 1: 'Tumour' (1)", for messages.
std::string DescribeLayers(const SlicerSegmentation& segmentation);
}

#endif
