<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TxkTextureAtlas" class="vtkTxkTextureAtlas" label="Txk Texture Atlas">
      <Documentation short_help="Charts, conformal flattening and packing of a surface into one texture, with its distortion."
                     long_help="Cuts a surface into disk-shaped charts, flattens each by least-squares conformal maps and packs them into [0,1]x[0,1], with the distortion as cell and field arrays.">
        Cuts the surface into charts (region growing on normal deviation, optionally stopped at
        sharp edges and material changes; every chart a topological disk), flattens every chart with
        a least-squares conformal map (no flipped triangle: a chart that flips is projected to its
        plane or split), and packs the charts into [0,1]x[0,1] for a texture of Resolution texels,
        with a gutter of 2^MipLevels texels so that mip-mapping does not blend charts. The output has
        its seams split (each copy of a point carries every point array), TCoords, the cell arrays
        ChartId, L2Stretch, LinfStretch, ConformalDistortion and AreaDistortion, and field data with
        the totals (normalized stretch, utilization, chart count, flipped triangles, overlaps).
        Polygons are triangulated; degenerate and repeated triangles are dropped; non-manifold
        edges and vertices are cut. On several ranks every rank gathers all pieces (each rank then
        holds the whole surface), computes the same atlas and keeps its own piece's triangles.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The surface to make an atlas of.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MaxNormalDeviation" command="SetMaxNormalDeviation" number_of_elements="1" default_values="55">
        <DoubleRangeDomain name="range" min="0.1" max="179"/>
        <Documentation>Largest angle (degrees) between a triangle's normal and the mean normal of its
          chart. Smaller: more, flatter charts with less stretch. Where the gutters cost little,
          charts with an angle 1.375 times smaller are tried as well and the denser packing is
          kept (field data AtlasNormalDeviation).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxCharts" command="SetMaxCharts" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>At most this many charts (0: no limit): the normal limit is widened until
          the flattened and merged charts are no more, and the fewest found are kept. Where that
          is not enough (wide charts are split again where they are not disks, flip or stretch
          past MaxChartStretch), the smallest charts merge into neighbours while each union is a
          disk that flattens without flips within MaxChartStretch; a warning says when the count
          is still not reached (a chart per connected piece at least). Long charts are cut into
          fewer, longer pieces to stay within it.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxChartArea" command="SetMaxChartArea" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest chart area in the surface's units (0: no limit); merged and
          attached charts keep it too, as they keep MaxChartTriangles.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxChartTriangles" command="SetMaxChartTriangles" number_of_elements="1" default_values="20000">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Most triangles in a chart (0: no limit). The flattening of a chart costs more
          than linearly in its size, so the limit keeps big surfaces fast.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RigidIterations" command="SetRigidIterations" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>As-rigid-as-possible iterations refining every chart's conformal map (0: off;
          10 is plenty): lower stretch and area distortion for a little more angle distortion. A
          refinement that would flip or overlap a triangle, or stretch the chart further, is not
          kept.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxChartStretch" command="SetMaxChartStretch" number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest L2 stretch of a flattened chart (0: no limit, else at least 1): a
          chart stretched further, as charts far from flat are, is split in two and its pieces
          flattened again; a small chart attached to a neighbour grows by no more.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MergeCharts" command="SetMergeCharts" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Merge flattened charts with their neighbours, and attach small charts to a
          larger neighbour, where the gutters take a large share of the atlas: fewer charts and a
          denser atlas for a little more distortion, within MergeMaxStretch and
          MergeMaxLinf.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MergeMaxStretch" command="SetMergeMaxStretch" number_of_elements="1" default_values="1.04">
        <DoubleRangeDomain name="range" min="1" max="100"/>
        <Documentation>Largest L2 stretch of a merged chart, or of the triangles attached to a
          chart; MaxChartStretch bounds it too.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeMaxLinf" command="SetMergeMaxLinf" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Largest Linf stretch of a triangle of a merged chart, or of a triangle
          attached to a chart.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RespectFeatureEdges" command="SetRespectFeatureEdges" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Never let a chart cross an edge sharper than FeatureAngle.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1" default_values="60">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Dihedral angle (degrees) above which an edge is a feature edge (0: every edge
          that is not flat).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RespectFeatureEdges" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <StringVectorProperty name="MaterialArrayName" command="SetMaterialArrayName" number_of_elements="1" default_values="">
        <Documentation>A one-component cell array (e.g. material ids, of any type, compared
          exactly) whose changes are chart boundaries; empty: none.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="1024">
        <IntRangeDomain name="range" min="8" max="65536"/>
        <Documentation>Texels along each side of the square texture the atlas is packed for.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxPackingGrid" command="SetMaxPackingGrid" number_of_elements="1" default_values="1024">
        <IntRangeDomain name="range" min="128" max="16384"/>
        <Documentation>The packer's finest working grid in cells per side: charts are placed to the
          texel up to that resolution, to Resolution / MaxPackingGrid texels above it. Raising it
          with a larger Resolution packs denser, at a cost that grows faster than the cells;
          lowering it packs faster and less densely.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MipLevels" command="SetMipLevels" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="10"/>
        <Documentation>Mip levels below level 0 the gutter must survive: charts are 2^MipLevels
          texels apart at level 0, so no texel of those levels mixes two charts.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GutterTexels" command="SetGutterTexels" number_of_elements="1" default_values="-1">
        <Documentation>The gutter in level-0 texels; negative: 2^MipLevels.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RotateCharts" command="SetRotateCharts" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Rotate charts (minimum-area rectangle, quarter turns) for a tighter packing.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MergeCoincidentPoints" command="SetMergeCoincidentPoints" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Points at exactly the same position are one point for charting, so that
          meshes whose points readers split (OBJ, PLY where normals or texture coordinates
          change) and triangle soups are charted as surfaces; each input point keeps its own
          vertex and arrays. Off: charts follow the input's connectivity.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
