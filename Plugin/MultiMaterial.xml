<ServerManagerConfiguration>
  <!-- One proxy per class of Filters/; labels give the names in the menus and in
       paraview.simple (label without spaces), property labels those of the
       properties. -->
  <ProxyGroup name="sources">
    <SourceProxy name="MultiMaterialImageReader"
                 class="vtkMultiMaterialImageReader"
                 label="Multi-Material Image Reader">
      <Documentation
        short_help="Read a label image, refusing the malformed files VTK's readers crash on."
        long_help="Reads .nii, .nii.gz, .mha, .mhd, .nrrd (3D Slicer .seg.nrrd included) and .vti label images with VTK's reader for the format, after checking the header.">
        Picks VTK's reader by the file's extension and checks the header before that
        reader sees it: NIfTI, MetaImage and NRRD headers that make VTK's readers crash
        or hang (an unknown NIfTI datatype, a file shorter than its header announces,
        an overlong MetaImage field name, a NRRD header with other than 2 or 3 image
        axes, ...) are refused with one error naming the file and the problem. Choose
        it in the reader dialog when opening such a file. A 3D Slicer segmentation
        (.seg.nrrd) brings its segments' names and colours, which the Multi-Material
        Marching Cubes filter carries to its output.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>
          The label image file.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Layer"
                         label="Layer"
                         command="SetLayer"
                         number_of_elements="1"
                         default_values="-1">
        <Documentation>
          The layer read from an image with several components per voxel, from 0: one
          of a multi-layer 3D Slicer segmentation's layers (its segments overlap, so one
          surface cannot hold them all and such a file is refused until a layer is
          picked), or a component of any multi-component image. -1 reads them all.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="nii nii.gz mha mhd nrrd vti"
                       file_description="Label image, header checked (Multi-Material)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="MultiMaterialMarchingCubes"
                 class="vtkMultiMaterialMarchingCubes"
                 label="Multi-Material Marching Cubes">
      <Documentation
        short_help="One shared, closed surface for all labels of a label image (M3C)."
        long_help="Multi-material marching cubes (Wu and Sullivan 2003) of a label image.">
        Extracts, in one sweep over a label image, every boundary between two materials
        exactly once: each non-background material gets a closed, consistently oriented
        surface and neighbouring materials share their interface. Images with one
        dimension of size 1 give line segments. The cell array BoundaryLabels (the two
        labels a triangle separates; the background always in component 1) is the
        active cell scalars, so the result is coloured by material pair; a Threshold on
        one BoundaryLabels component extracts the surface of one material.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>
          A vtkImageData with one integer label per point (floating-point arrays are
          accepted when every value is integral).
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="SelectInputScalars"
                            label="Label Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array holding the material labels.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="BackgroundLabel"
                         label="Background Label"
                         command="SetBackgroundLabel"
                         number_of_elements="1"
                         default_values="0">
        <Documentation>
          The label of the material that surrounds everything. Triangles between the
          background and another material carry the background in BoundaryLabels
          component 1.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CloseBoundary"
                         label="Close Boundary"
                         command="SetCloseBoundary"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Treat the image as surrounded by the background label, so that materials
          touching the image border are closed there. Off, surfaces stay open at the
          border.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SelectedLabels"
                         label="Selected Labels"
                         command="SetSelectedLabel"
                         set_number_command="SetNumberOfSelectedLabels"
                         repeat_command="1"
                         use_index="1"
                         number_of_elements_per_command="1"
                         number_of_elements="0">
        <Documentation>
          Labels to extract. Empty (default): every label. Otherwise the labels not
          listed are treated as background.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PriorityLabels"
                         label="Priority Labels"
                         command="SetPriorityLabel"
                         set_number_command="SetNumberOfPriorityLabels"
                         repeat_command="1"
                         use_index="1"
                         number_of_elements_per_command="1"
                         number_of_elements="0"
                         panel_visibility="advanced">
        <Documentation>
          Connectivity priority: where a face is ambiguous, the listed labels stay
          connected first, the first listed first; labels not listed follow in
          increasing label order (by default the smaller label wins).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutputPointsPrecision"
                         label="Output Points Precision"
                         command="SetOutputPointsPrecision"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
          <Entry value="2" text="Default"/>
        </EnumerationDomain>
        <Documentation>
          Default: single precision for axis-aligned images, double precision for
          rotated ones (where float rounding could make nearly coplanar triangles
          cross). Single or Double force one.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MaximumOutputMemory"
                            label="Maximum Output Memory"
                            command="SetMaximumOutputMemory"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          MiB the output may take; a larger surface (estimated after the first pass)
          is refused with an error instead of exhausting memory. 0: the memory
          available when the filter runs.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="AllowFragmentedLabels"
                         label="Allow Fragmented Labels"
                         command="SetAllowFragmentedLabels"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Mesh labels even when they look like the intensities of an MRI or CT rather
          than a segmentation. Off (default), a 3D image whose surface crosses at least
          10,000 cubes with more than 10 triangles per cube (segmentations give at most
          about 6) is refused with an error after the first pass, before the output is
          allocated, instead of meshing hundreds of materials into gigabytes.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="LabelTableFileName"
                            label="Label Table"
                            command="SetLabelTableFileName"
                            number_of_elements="1"
                            panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>
          A label table file that names the labels and gives their colours: a mricron
          names file (.txt, with the .lut palette of the same name beside it) or palette
          (.lut), an ITK-SNAP label description, or a FreeSurfer or 3D Slicer colour
          table. The output's field data then carries LabelValues, LabelNames and
          LabelColours, one entry per label of the table. Empty (default): none. In the
          Python shell, multimaterial.label_names.apply_label_names(display) colours a
          display by material in these colours and names the materials in its legend.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="NumberOfMaterials"
                         command="GetNumberOfMaterials"
                         information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>
          Distinct materials (background included) seen in the last run.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Multi-Material"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MultiMaterialSmooth"
                 class="vtkMultiMaterialSmooth"
                 label="Multi-Material Smooth">
      <Documentation
        short_help="Smooth a multi-material surface so that it stays one shared surface."
        long_help="Junction-aware smoothing of a Multi-Material Marching Cubes surface.">
        Moves the points of a multi-material surface and never its cells, so every
        material stays closed and every interface shared. Corner nodes stay, edge nodes
        move only along their junction curve, nodes on the image border stay on its
        planes; no point moves farther than the constraint distance, and moves that
        would flip a triangle or make triangles cross are undone.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="2"/>
        <Documentation>
          A surface with the cell array BoundaryLabels, as made by Multi-Material
          Marching Cubes (triangles, or segments of a 2D image).
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="SmoothingMethod"
                         label="Smoothing Method"
                         command="SetSmoothingMethod"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Laplacian"/>
          <Entry value="1" text="Windowed Sinc"/>
        </EnumerationDomain>
        <Documentation>
          Windowed Sinc (default): Taubin's non-shrinking low-pass filter over the
          junction-aware averaging. Laplacian: the paper's x += lambda (mean - x), which
          shrinks.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfIterations"
                         label="Number Of Iterations"
                         command="SetNumberOfIterations"
                         number_of_elements="1"
                         default_values="40">
        <IntRangeDomain name="range" min="0" max="500"/>
        <Documentation>
          Laplacian passes, or the degree of the windowed sinc filter. 0 passes the
          input through.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="RelaxationFactor"
                            label="Relaxation Factor"
                            command="SetRelaxationFactor"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="SmoothingMethod" value="0"/>
        </Hints>
        <Documentation>
          Laplacian: the fraction lambda of the way to the neighbours' mean a point
          moves in a pass, in (0, 1].
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="PassBand"
                            label="Pass Band"
                            command="SetPassBand"
                            number_of_elements="1"
                            default_values="0.15">
        <DoubleRangeDomain name="range" min="0.001" max="1.999"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="SmoothingMethod" value="1"/>
        </Hints>
        <Documentation>
          Windowed sinc: the cut-off on the spectrum [0, 2] of the Laplacian; lower
          values smooth more and need more iterations.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="ConstrainMotion"
                         label="Constrain Motion"
                         command="SetConstrainMotion"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Bound how far a point may move from where the extractor put it.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ConstraintDistance"
                            label="Constraint Distance"
                            command="SetConstraintDistance"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="ConstrainMotion" value="1"/>
        </Hints>
        <Documentation>
          The bound in world units. 0: half the smallest voxel spacing, from the
          input's field data VoxelSpacing.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="PreventIntersections"
                         label="Prevent Intersections"
                         command="SetPreventIntersections"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Undo the moves that make triangles cross (a search over the whole surface).
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Multi-Material"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="MultiMaterialDecimate"
                 class="vtkMultiMaterialDecimate"
                 label="Multi-Material Decimate">
      <Documentation
        short_help="Simplify a multi-material surface, keeping every material closed."
        long_help="Decimation of a Multi-Material Marching Cubes surface under M3C's constraints.">
        Removes triangles while every material stays closed with its topology, every
        interface stays shared, junction curves keep their corner nodes and no
        triangle flips or crosses another. BoundaryLabels is carried, NodeType
        recomputed.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="2"/>
        <Documentation>
          A surface with the cell array BoundaryLabels, from Multi-Material Marching
          Cubes or Multi-Material Smooth.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="DecimationMethod"
                         label="Decimation Method"
                         command="SetDecimationMethod"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Vertex Removal"/>
          <Entry value="1" text="Edge Collapse"/>
        </EnumerationDomain>
        <Documentation>
          Edge Collapse (default): quadric error with M3C's junction constraints.
          Vertex Removal: the paper's distance criteria; points never move.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="TargetReduction"
                            label="Target Reduction"
                            command="SetTargetReduction"
                            number_of_elements="1"
                            default_values="0.9">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Fraction of the triangles to remove; decimation stops earlier when no step
          keeps the constraints or the maximum error.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumError"
                            label="Maximum Error"
                            command="SetMaximumError"
                            number_of_elements="1"
                            default_values="1e+299">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Bound on the distance between input and output surfaces in world units
          (default: no bound); whichever of it and the target stops first wins.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="PreventIntersections"
                         label="Prevent Intersections"
                         command="SetPreventIntersections"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Refuse the steps whose new triangles would touch other triangles (a search
          in a grid of the triangles every round).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfStreamDivisions"
                         label="Number Of Stream Divisions"
                         command="SetNumberOfStreamDivisions"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>
          Mesh, smooth and decimate each piece in this many blocks, one after another,
          so that memory follows a block; the blocks are decimated with their seams
          locked, then joined and decimated again with nothing locked.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="AchievedReduction"
                            command="GetAchievedReduction"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          Fraction of the triangles removed by the last run.
        </Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="Multi-Material"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="MultiMaterialExtractMaterial"
                 class="vtkMultiMaterialExtractMaterial"
                 label="Multi-Material Extract Material">
      <Documentation
        short_help="Each material's closed, outward-oriented surface, one block per material."
        long_help="Splits a multi-material surface into one closed surface per material.">
        One block per material, named from the label table when the input carries one
        (else label_N): the material's triangles of the shared surface, each oriented
        out of the material, over its own points. Point data SharedPointIds and cell
        data SharedCellIds give the ids in the input, so interfaces match between
        blocks; NeighbourLabel names the material on each cell's other side.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="2"/>
        <Documentation>
          A surface with the cell array BoundaryLabels, from Multi-Material Marching
          Cubes, Smooth or Decimate.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="SelectedLabels"
                         label="Selected Labels"
                         command="SetSelectedLabel"
                         set_number_command="SetNumberOfSelectedLabels"
                         repeat_command="1"
                         use_index="1"
                         number_of_elements_per_command="1"
                         number_of_elements="0">
        <Documentation>
          Materials to extract, one block each in the order listed. Empty (default):
          every material but the background, in increasing label order.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Multi-Material"/>
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
