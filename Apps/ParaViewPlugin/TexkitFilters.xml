<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TxkTextureMapToPlane" class="vtkTxkTextureMapToPlane" label="Txk Texture Map To Plane">
      <Documentation short_help="Texture coordinates from a plane O + s·i + t·j."
                     long_help="Gives every point (u, v) = (s, t) of its orthogonal projection onto the plane O + s·i + t·j.">
        Texture coordinates from the plane parameterization (x,y,z) = O + s·i + t·j: every point
        gets (u, v) = (s, t) of its orthogonal projection onto the plane. The axes i and j need not be
        orthogonal or of unit length but must not be colinear.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>The dataset to texture.</Documentation>
      </InputProperty>
      <IntVectorProperty name="PlaneMode" command="SetPlaneMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Explicit"/>
          <Entry value="1" text="Least Squares"/>
          <Entry value="2" text="Bounding Box"/>
        </EnumerationDomain>
        <Documentation>Where the plane comes from. Explicit: Origin, AxisI and AxisJ. Least Squares:
          the plane fitted through the area-weighted moments of the input, with i and j along its two
          principal axes of largest extent, so that the projection spans exactly [0,1]x[0,1].
          Bounding Box: the plane of the two largest bounding-box extents, with O at the box's
          minimum corner and i, j its edges. In a distributed run (pvbatch with MPI) the fit covers the pieces of every rank, so all pieces get the same mapping.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="0 0 0">
        <Documentation>The plane's origin O, where (u, v) = (0, 0).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="PlaneMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AxisI" command="SetAxisI" number_of_elements="3" default_values="1 0 0">
        <Documentation>The axis i: O + i has (u, v) = (1, 0).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="PlaneMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AxisJ" command="SetAxisJ" number_of_elements="3" default_values="0 1 0">
        <Documentation>The axis j: O + j has (u, v) = (0, 1).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="PlaneMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SRange" command="SetSRange" number_of_elements="2" default_values="0 1">
        <Documentation>The plane coordinates s0, s1 that become u = 0 and u = 1:
          u = (s - s0)/(s1 - s0). They must be finite and different.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TRange" command="SetTRange" number_of_elements="2" default_values="0 1">
        <Documentation>The plane coordinates t0, t1 that become v = 0 and v = 1:
          v = (t - t0)/(t1 - t0). They must be finite and different.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="TCoordsArrayName" command="SetTCoordsArrayName" number_of_elements="1"
                            default_values="TCoords">
        <Documentation>Name of the texture-coordinate array written.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutputPrecision" command="SetOutputPrecision" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
        </EnumerationDomain>
        <Documentation>Store the texture coordinates as float (Single) or double.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeJacobian" command="SetComputeJacobian" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Add the point array TCoordsJacobian (du/dx du/dy du/dz dv/dx dv/dy dv/dz).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeObjectCoordinates" command="SetComputeObjectCoordinates" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Add the point array ObjectCoordinates: the position in an orthonormal frame on the plane.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="TxkTwoStageTextureMap" class="vtkTxkTwoStageTextureMap" label="Txk Two-Stage Texture Map">
      <Documentation short_help="Two-stage texture mapping through a plane, cylinder, sphere or box."
                     long_help="Puts the texture on an intermediate surface (plane, cylinder, sphere or box) and carries every point to it by one of four projections (Bier and Sloan 1986).">
        Two-stage texture mapping: the texture lies on an intermediate surface (plane, cylinder,
        sphere or box with a 3x2 atlas) with its canonical mapping, and every point takes the texture
        coordinates of the point of that surface it is projected to: along the object's normal, along
        the intermediate surface's normal, along the ray from the object's centroid, or along the view
        ray from ViewPoint reflected about the normal. Rays that miss fall back to the intermediate
        surface's normal and are flagged 1 in the point array TwoStageMiss.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>The dataset to texture.</Documentation>
      </InputProperty>
      <IntVectorProperty name="IntermediateSurface" command="SetIntermediateSurface" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Plane"/>
          <Entry value="1" text="Cylinder"/>
          <Entry value="2" text="Sphere"/>
          <Entry value="3" text="Box"/>
        </EnumerationDomain>
        <Documentation>The intermediate surface the texture is put on first.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Projection" command="SetProjection" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Object Normal"/>
          <Entry value="1" text="Intermediate Normal"/>
          <Entry value="2" text="Centroid Ray"/>
          <Entry value="3" text="Reflected Ray"/>
        </EnumerationDomain>
        <Documentation>How points are carried to the intermediate surface. Object Normal and
          Reflected Ray on several ranks ask the input for one ghost level (removed again), so
          that normals computed on a piece boundary match a serial run.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutomaticPlacement" command="SetAutomaticPlacement" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Fit the intermediate surface around the input along its principal axes,
          instead of Center, Axis, ReferenceDirection, Radius, Height and Size. In a distributed run (pvbatch with MPI) the fit covers the pieces of every rank, so all pieces get the same mapping.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CentroidMode" command="SetCentroidMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Bounding Box"/>
          <Entry value="1" text="Area-Weighted Centroid"/>
        </EnumerationDomain>
        <Documentation>The object's centre, used by Centroid Ray and by the automatic placement.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3" default_values="0 0 0">
        <Documentation>Centre of the intermediate surface.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Axis" command="SetAxis" number_of_elements="3" default_values="0 0 1">
        <Documentation>Cylinder axis, sphere polar axis, plane normal, box Z axis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ReferenceDirection" command="SetReferenceDirection" number_of_elements="3"
                            default_values="1 0 0">
        <Documentation>Direction of u = 0 on the cylinder and sphere, of u on the plane, the box's X
          axis; its part perpendicular to Axis is used.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1">
        <Documentation>Radius of the cylinder or sphere.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Height" command="SetHeight" number_of_elements="1" default_values="1">
        <Documentation>Length along the cylinder's axis that v = 0..1 spans, centred on Center.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Size" command="SetSize" number_of_elements="3" default_values="1 1 1">
        <Documentation>Box edge lengths along X, Y, Z; the plane's rectangle uses the first two.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewPoint" command="SetViewPoint" number_of_elements="3" default_values="0 0 10">
        <Documentation>The eye position for Reflected Ray.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SeamMode" command="SetSeamMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Split Seam"/>
          <Entry value="1" text="No Split"/>
        </EnumerationDomain>
        <Documentation>Duplicate points along the cylinder's or sphere's seam so no cell wraps round
          the texture, and for the box, points of cells straddling two faces so that every cell
          stays in one tile of the atlas (polydata and unstructured grids).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PoleMode" command="SetPoleMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Split Poles"/>
          <Entry value="1" text="Keep Poles"/>
        </EnumerationDomain>
        <Documentation>With Split Seam, give each cell its own copy of a point mapped to a sphere pole.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TCoordsArrayName" command="SetTCoordsArrayName" number_of_elements="1"
                            default_values="TCoords">
        <Documentation>Name of the texture-coordinate array written.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutputPrecision" command="SetOutputPrecision" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
        </EnumerationDomain>
        <Documentation>Store the texture coordinates as float (Single) or double.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="TxkApplyTexture" class="vtkTxkApplyTexture" label="Txk Apply Texture">
      <Documentation short_help="Samples a 2D image texture at every point or cell with Texkit's filtering."
                     long_help="Samples an image texture at the texture coordinates of every point (or cell) with point, bilinear, mip-mapped, anisotropic, EWA or exact-area filtering.">
        Samples the texture image (second input) at the texture coordinates of every point of the
        dataset (first input), or at the mean texture coordinates of every cell, and adds the result
        as an array. sRGB colour images are linearised before filtering; data images (height or
        normal maps) never are. The mip-mapped methods need a footprint: given derivative arrays,
        the mapping's Jacobian with a sample spacing, or the mesh's 1-ring neighbourhoods.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="2,3"/>
        <Documentation>The dataset with texture coordinates.</Documentation>
      </InputProperty>
      <InputProperty name="Texture" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The texture: a 2D image of 1 to 4 components, e.g. from the Texkit image reader.</Documentation>
      </InputProperty>
      <IntVectorProperty name="FilterMethod" command="SetFilterMethod" number_of_elements="1" default_values="5">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Point"/>
          <Entry value="1" text="Bilinear"/>
          <Entry value="2" text="Mip nearest level, point (option 1)"/>
          <Entry value="3" text="Mip both levels, point (option 2)"/>
          <Entry value="4" text="Mip nearest level, bilinear (option 3)"/>
          <Entry value="5" text="Trilinear (option 4)"/>
          <Entry value="6" text="Anisotropic"/>
          <Entry value="7" text="EWA"/>
          <Entry value="8" text="Area (reference)"/>
        </EnumerationDomain>
        <Documentation>How the texels under a sample are filtered.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WrapU" command="SetWrapU" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Repeat"/>
          <Entry value="2" text="Mirror"/>
          <Entry value="3" text="Border"/>
        </EnumerationDomain>
        <Documentation>What happens outside [0, 1] in u.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WrapV" command="SetWrapV" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Repeat"/>
          <Entry value="2" text="Mirror"/>
          <Entry value="3" text="Border"/>
        </EnumerationDomain>
        <Documentation>What happens outside [0, 1] in v.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BorderColor" command="SetBorderColor" number_of_elements="4"
                            default_values="0 0 0 0">
        <Documentation>Colour of the Border wrap mode and of NaN texture coordinates (linear).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LodBias" command="SetLodBias" number_of_elements="1" default_values="0">
        <Documentation>Added to the level of detail: positive blurs, negative sharpens.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaxAnisotropy" command="SetMaxAnisotropy" number_of_elements="1"
                         default_values="16">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Largest footprint axis ratio the Anisotropic and EWA methods honour.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LodRule" command="SetLodRule" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lecture max axis"/>
          <Entry value="1" text="Major axis"/>
          <Entry value="2" text="Area root"/>
          <Entry value="3" text="Lecture width blend"/>
          <Entry value="4" text="Axis width blend"/>
        </EnumerationDomain>
        <Documentation>How the isotropic mip methods turn the footprint into a level of detail.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProbeWeights" command="SetProbeWeights" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Box"/>
          <Entry value="1" text="Gaussian"/>
        </EnumerationDomain>
        <Documentation>How the Anisotropic method weights its probes along the footprint: Box (equal
        weights, best against a box-filtered pixel) or Gaussian (best against a Gaussian pixel filter).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ApplicationMode" command="SetApplicationMode" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None (texel)"/>
          <Entry value="1" text="Decal"/>
          <Entry value="2" text="Modulate"/>
          <Entry value="3" text="Blend"/>
          <Entry value="4" text="Add"/>
        </EnumerationDomain>
        <Documentation>How the texel meets the surface colour (OpenGL texture environment equations).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BlendColor" command="SetBlendColor" number_of_elements="3"
                            default_values="1 1 1">
        <Documentation>The constant colour of the Blend mode.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SurfaceColor" command="SetSurfaceColor" number_of_elements="4"
                            default_values="1 1 1 1">
        <Documentation>The surface colour (linear RGBA) when no surface colour array is named.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="SurfaceColorArrayName" command="SetSurfaceColorArrayName"
                            number_of_elements="1" default_values="">
        <Documentation>A point array with the surface colour (empty: the constant Surface Color).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="TextureColorSpace" command="SetTextureColorSpace" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="sRGB"/>
          <Entry value="2" text="Linear"/>
          <Entry value="3" text="Data (never linearised)"/>
        </EnumerationDomain>
        <Documentation>How the texture's values are read; Automatic follows the reader's IsSRGB flag.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="PyramidFileName" command="SetPyramidFileName" number_of_elements="1"
                            default_values="" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>A mip-mapped .tx or OpenEXR file (maketx, oiiotool -otex) whose stored levels are
          used instead of a pyramid built from the Texture input (empty: build it).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutputEncoding" command="SetOutputEncoding" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Linear float"/>
          <Entry value="1" text="sRGB 8-bit"/>
        </EnumerationDomain>
        <Documentation>Storage of the output array.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FootprintSource" command="SetFootprintSource" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None (level 0)"/>
          <Entry value="1" text="Derivative arrays"/>
          <Entry value="2" text="Mapping Jacobian"/>
          <Entry value="3" text="Mesh 1-ring"/>
        </EnumerationDomain>
        <Documentation>Where the texture-coordinate derivatives of one sample come from. Mesh
          1-ring on several ranks asks its input for one ghost level (and removes it again), so
          that points on a piece boundary get the same footprint as in a serial run.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="DUVDXArrayName" command="SetDUVDXArrayName" number_of_elements="1"
                            default_values="dUVdx">
        <Documentation>2-component point array dUV/dx (Derivative arrays).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="DUVDYArrayName" command="SetDUVDYArrayName" number_of_elements="1"
                            default_values="dUVdy">
        <Documentation>2-component point array dUV/dy (Derivative arrays).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="JacobianArrayName" command="SetJacobianArrayName" number_of_elements="1"
                            default_values="TCoordsJacobian">
        <Documentation>6-component point array of the mapping's Jacobian (Mapping Jacobian).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="SampleSpacing" command="SetSampleSpacing" number_of_elements="1"
                            default_values="0">
        <Documentation>World units between two samples (Mapping Jacobian needs it positive; Mesh 1-ring: 0 means one sample per vertex).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="TCoordsArrayName" command="SetTCoordsArrayName" number_of_elements="1"
                            default_values="">
        <Documentation>The texture-coordinate point array (empty: the active texture coordinates).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OutputArrayName" command="SetOutputArrayName" number_of_elements="1"
                            default_values="TextureColor">
        <Documentation>Name of the array written.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutputAssociation" command="SetOutputAssociation" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Points"/>
          <Entry value="1" text="Cells"/>
        </EnumerationDomain>
        <Documentation>Sample at the points or at the cells (mean texture coordinates of their points).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="TxkTextureMapToCylinder" class="vtkTxkTextureMapToCylinder" label="Txk Texture Map To Cylinder">
      <Documentation short_help="Texture coordinates from a cylinder, split at the seam."
                     long_help="Gives every point (u, v) = (A (theta - theta0)/2pi, B (z - z0)/h) of its angle about and height along a cylinder axis, and splits the seam so no cell wraps.">
        The lecture's cylinder (x,y,z) = (r cos(theta), r sin(theta), z) inverted: u = A (theta - Theta0)/360°,
        v = B (z - Z0)/Height, theta measured right-handed about Axis from ReferenceDirection. With
        AutomaticFrame the axis, reference, base and height are fitted to the input's principal axes.
        Split Seam duplicates the points along the seam so no cell interpolates across it (polygonal and
        unstructured data only; other datasets are mapped without splitting).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>The dataset to texture.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AutomaticFrame" command="SetAutomaticFrame" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Fit Base, Axis, ReferenceDirection and Height to the input (area-weighted principal axes). In a distributed run (pvbatch with MPI) the fit covers the pieces of every rank, so all pieces get the same mapping.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Base" command="SetBase" number_of_elements="3" default_values="0 0 0">
        <Documentation>Point on the axis where z = 0.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticFrame" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Axis" command="SetAxis" number_of_elements="3" default_values="0 0 1">
        <Documentation>Direction of the cylinder's axis.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticFrame" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ReferenceDirection" command="SetReferenceDirection" number_of_elements="3"
                            default_values="1 0 0">
        <Documentation>Direction of theta = 0 (its part perpendicular to the axis is used).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticFrame" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Height" command="SetHeight" number_of_elements="1" default_values="1">
        <Documentation>Height h of one texture repeat along the axis (> 0).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticFrame" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="A" command="SetA" number_of_elements="1" default_values="1">
        <Documentation>Fraction of the texture's width one full turn covers (> 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Theta0" command="SetTheta0" number_of_elements="1" default_values="0">
        <Documentation>Angle in degrees where u = 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="B" command="SetB" number_of_elements="1" default_values="1">
        <Documentation>Fraction of the texture's height one Height covers (non-zero).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Z0" command="SetZ0" number_of_elements="1" default_values="0">
        <Documentation>Height along the axis, from Base, where v = 0.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SeamMode" command="SetSeamMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Split Seam"/>
          <Entry value="1" text="No Split"/>
        </EnumerationDomain>
        <Documentation>Duplicate the points along the seam (Split Seam), or keep the input's topology and one coordinate per point as VTK's own texture maps do (No Split).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PoleMode" command="SetPoleMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Split Poles"/>
          <Entry value="1" text="Keep Poles"/>
        </EnumerationDomain>
        <Documentation>With Split Seam: give every cell its own copy of the points on the axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeJacobian" command="SetComputeJacobian" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Add the point array TCoordsJacobian (du/dx du/dy du/dz dv/dx dv/dy dv/dz).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeObjectCoordinates" command="SetComputeObjectCoordinates" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Add the point array ObjectCoordinates: the position in the cylinder's frame.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TCoordsArrayName" command="SetTCoordsArrayName" number_of_elements="1"
                            default_values="TCoords">
        <Documentation>Name of the texture-coordinate array written.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutputPrecision" command="SetOutputPrecision" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
        </EnumerationDomain>
        <Documentation>Store the output arrays as float (Single) or double.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="TxkTextureMapToSphere" class="vtkTxkTextureMapToSphere" label="Txk Texture Map To Sphere">
      <Documentation short_help="Texture coordinates from a sphere, split at the seam and the poles."
                     long_help="Gives every point (u, v) = (A (theta - theta0)/2pi, B (phi - phi0)/pi) of its longitude and colatitude about a centre, and splits the seam and the poles so no cell wraps or shears.">
        The lecture's sphere (x,y,z) = (r cos(theta) sin(phi), r sin(theta) sin(phi), r cos(phi)) inverted:
        u = A (theta - Theta0)/360°, v = B (phi - Phi0)/180°, with theta right-handed about PolarAxis from
        ReferenceDirection and phi measured from PolarAxis. Split Seam duplicates the points along the seam;
        Split Poles gives every cell its own copy of a pole point (polygonal and unstructured data only; other
        datasets are mapped without splitting).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>The dataset to texture.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AutomaticCenter" command="SetAutomaticCenter" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off"/>
          <Entry value="1" text="Bounding Box"/>
          <Entry value="2" text="Area-Weighted Centroid"/>
        </EnumerationDomain>
        <Documentation>Where the centre comes from: the Center property, the bounding box's centre, or the surface's area-weighted centroid. In a distributed run (pvbatch with MPI) the fit covers the pieces of every rank, so all pieces get the same mapping.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3" default_values="0 0 0">
        <Documentation>Centre of the sphere (with Automatic Center Off).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticCenter" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PolarAxis" command="SetPolarAxis" number_of_elements="3" default_values="0 0 1">
        <Documentation>Direction of the north pole (phi = 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ReferenceDirection" command="SetReferenceDirection" number_of_elements="3"
                            default_values="1 0 0">
        <Documentation>Direction of theta = 0 (its part perpendicular to the polar axis is used).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="A" command="SetA" number_of_elements="1" default_values="1">
        <Documentation>Fraction of the texture's width one full turn covers (> 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Theta0" command="SetTheta0" number_of_elements="1" default_values="0">
        <Documentation>Longitude in degrees where u = 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="B" command="SetB" number_of_elements="1" default_values="1">
        <Documentation>Fraction of the texture's height pole-to-pole covers (non-zero).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Phi0" command="SetPhi0" number_of_elements="1" default_values="0">
        <Documentation>Colatitude in degrees where v = 0.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SeamMode" command="SetSeamMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Split Seam"/>
          <Entry value="1" text="No Split"/>
        </EnumerationDomain>
        <Documentation>Duplicate the points along the seam (Split Seam), or keep the input's topology and one coordinate per point as VTK's own texture maps do (No Split).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PoleMode" command="SetPoleMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Split Poles"/>
          <Entry value="1" text="Keep Poles"/>
        </EnumerationDomain>
        <Documentation>With Split Seam: give every cell its own copy of a pole point, with the cell's mean u.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeJacobian" command="SetComputeJacobian" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Add the point array TCoordsJacobian (du/dx du/dy du/dz dv/dx dv/dy dv/dz).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeObjectCoordinates" command="SetComputeObjectCoordinates" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Add the point array ObjectCoordinates: the position in the sphere's frame.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TCoordsArrayName" command="SetTCoordsArrayName" number_of_elements="1"
                            default_values="TCoords">
        <Documentation>Name of the texture-coordinate array written.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutputPrecision" command="SetOutputPrecision" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
        </EnumerationDomain>
        <Documentation>Store the output arrays as float (Single) or double.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="TxkDisplacementMap" class="vtkTxkDisplacementMap" label="Txk Displacement Map">
      <Documentation short_help="Moves every point along its normal by a height read from an image texture."
                     long_help="Displacement mapping: p' = p + Scale (h - MidLevel) n, with h filtered by Texkit's sampler at the point's texture coordinates.">
        Moves every point of the surface (first input, with point normals and texture coordinates)
        along its unit normal by Scale times (h - MidLevel), h being the first channel of the
        texture (second input, read as data) filtered at one sample per vertex. The point array
        Displacement holds the offsets; the normals are the input's (recompute them to shade).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The surface, with point normals and texture coordinates.</Documentation>
      </InputProperty>
      <InputProperty name="Texture" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The height texture: a 2D image (first component used), e.g. from the Texkit image reader.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1" default_values="1">
        <Documentation>World units per unit of texture value.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MidLevel" command="SetMidLevel" number_of_elements="1" default_values="0.5">
        <Documentation>The texture value that does not move a point.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FilterMethod" command="SetFilterMethod" number_of_elements="1" default_values="5">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Point"/>
          <Entry value="1" text="Bilinear"/>
          <Entry value="2" text="Mip nearest level, point (option 1)"/>
          <Entry value="3" text="Mip both levels, point (option 2)"/>
          <Entry value="4" text="Mip nearest level, bilinear (option 3)"/>
          <Entry value="5" text="Trilinear (option 4)"/>
          <Entry value="6" text="Anisotropic"/>
          <Entry value="7" text="EWA"/>
          <Entry value="8" text="Area (reference)"/>
        </EnumerationDomain>
        <Documentation>How the texels under a sample are filtered.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WrapU" command="SetWrapU" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Repeat"/>
          <Entry value="2" text="Mirror"/>
          <Entry value="3" text="Border"/>
        </EnumerationDomain>
        <Documentation>What happens outside [0, 1] in u.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WrapV" command="SetWrapV" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Repeat"/>
          <Entry value="2" text="Mirror"/>
          <Entry value="3" text="Border"/>
        </EnumerationDomain>
        <Documentation>What happens outside [0, 1] in v.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LodBias" command="SetLodBias" number_of_elements="1" default_values="0">
        <Documentation>Added to the level of detail: positive blurs, negative sharpens.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="TxkBumpMap" class="vtkTxkBumpMap" label="Txk Bump Map">
      <Documentation short_help="Perturbs the point normals by a bump (height) map or a tangent-space normal map."
                     long_help="Blinn's bump mapping from a height texture, or a tangent-space normal map, in each point's tangent frame from its triangles' texture coordinates.">
        Replaces the point normals of the surface (first input, with point normals and texture
        coordinates) by normals perturbed with the texture (second input, read as data). Height:
        Blinn's bump mapping, heights Scale times the first channel, up = outwards, their
        derivatives taken from the mip-mapped texture at one sample per vertex so that bumps finer
        than the mesh fade. Normal map: RGB in [0, 1] decoded to [-1, 1], renormalized and mapped
        by the orthonormal tangent frame (dP/du, its handedness from the texture layout).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The surface, with point normals and texture coordinates.</Documentation>
      </InputProperty>
      <InputProperty name="Texture" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The height map (first component) or the RGB tangent-space normal map.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Height (bump map)"/>
          <Entry value="1" text="Normal map"/>
        </EnumerationDomain>
        <Documentation>What the texture holds.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1" default_values="1">
        <Documentation>World units per unit of height (Height mode only).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FilterMethod" command="SetFilterMethod" number_of_elements="1" default_values="5">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Point"/>
          <Entry value="1" text="Bilinear"/>
          <Entry value="2" text="Mip nearest level, point (option 1)"/>
          <Entry value="3" text="Mip both levels, point (option 2)"/>
          <Entry value="4" text="Mip nearest level, bilinear (option 3)"/>
          <Entry value="5" text="Trilinear (option 4)"/>
          <Entry value="6" text="Anisotropic"/>
          <Entry value="7" text="EWA"/>
          <Entry value="8" text="Area (reference)"/>
        </EnumerationDomain>
        <Documentation>How the texels under a sample are filtered.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WrapU" command="SetWrapU" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Repeat"/>
          <Entry value="2" text="Mirror"/>
          <Entry value="3" text="Border"/>
        </EnumerationDomain>
        <Documentation>What happens outside [0, 1] in u.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WrapV" command="SetWrapV" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Repeat"/>
          <Entry value="2" text="Mirror"/>
          <Entry value="3" text="Border"/>
        </EnumerationDomain>
        <Documentation>What happens outside [0, 1] in v.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LodBias" command="SetLodBias" number_of_elements="1" default_values="0">
        <Documentation>Added to the level of detail: positive blurs, negative sharpens.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="TxkEnvironmentMap" class="vtkTxkEnvironmentMap" label="Txk Environment Map">
      <Documentation short_help="Colours a surface by a latitude/longitude environment map: its mirror reflection or its normal."
                     long_help="Looks up the reflected view ray (chrome) or the point normal in an equirectangular environment image, mip-filtered over each point's 1-ring.">
        Adds a point array (float, linear colour, the image's channels) to the surface (first
        input, with point normals): the environment (second input, a latitude/longitude image: +Y
        up, the centre column looks along -Z, the left and right edges along +Z, the top row is the
        zenith) in the direction of the view ray from CameraPosition mirrored about the normal
        (Reflection), or of the normal itself (Normal). u wraps round the seam, v clamps at the
        poles; each point's footprint is the spread of its neighbours' lookup directions, so a
        curved mirror reads a blurred mip level where its reflection changes fast. Show the array
        with Map Scalars off to see the mirror unlit.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The surface, with point normals.</Documentation>
      </InputProperty>
      <InputProperty name="Texture" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The environment: a latitude/longitude (equirectangular) image.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Reflection"/>
          <Entry value="1" text="Normal"/>
        </EnumerationDomain>
        <Documentation>Look up the mirrored view ray, or the normal (for irradiance-like maps).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraPosition" command="SetCameraPosition" number_of_elements="3"
                            default_values="0 0 10">
        <Documentation>The eye, where the view rays start (Reflection mode).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FilterMethod" command="SetFilterMethod" number_of_elements="1" default_values="5">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Point"/>
          <Entry value="1" text="Bilinear"/>
          <Entry value="2" text="Mip nearest level, point (option 1)"/>
          <Entry value="3" text="Mip both levels, point (option 2)"/>
          <Entry value="4" text="Mip nearest level, bilinear (option 3)"/>
          <Entry value="5" text="Trilinear (option 4)"/>
          <Entry value="6" text="Anisotropic"/>
          <Entry value="7" text="EWA"/>
          <Entry value="8" text="Area (reference)"/>
        </EnumerationDomain>
        <Documentation>How the texels under a sample are filtered.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LodBias" command="SetLodBias" number_of_elements="1" default_values="0">
        <Documentation>Added to the level of detail: positive blurs (rough metal), negative sharpens.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TextureColorSpace" command="SetTextureColorSpace" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="sRGB"/>
          <Entry value="2" text="Linear"/>
          <Entry value="3" text="Data (never linearised)"/>
        </EnumerationDomain>
        <Documentation>How the image's values are read; Automatic follows the reader's IsSRGB flag (8-bit: sRGB).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName" command="SetOutputArrayName" number_of_elements="1"
                            default_values="EnvironmentColor">
        <Documentation>Name of the point array written.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
