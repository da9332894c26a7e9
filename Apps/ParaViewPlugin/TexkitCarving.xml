<ServerManagerConfiguration>
  <!-- Texkit::FiltersCarving: the 3D Shepp-Logan phantom, and volumes and surfaces carved out of
       a solid texture (issue 6). -->
  <ProxyGroup name="sources">
    <SourceProxy name="TxkSheppLoganSource" class="vtkTxkSheppLoganSource" label="Txk Shepp Logan Phantom">
      <Documentation short_help="The 3D Shepp-Logan head phantom as a density volume.">
        Ten uniform ellipsoids in [-1, 1]^3 with Kak and Slaney's centres, semi-axes, rotations and
        densities (or Yu, Ye and Wang's higher-contrast densities), scaled by Scale and sampled on
        WholeExtent; only the requested extent is computed.
      </Documentation>
      <IntVectorProperty name="Variant" command="SetVariant" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Kak-Slaney"/>
          <Entry value="1" text="Yu-Ye-Wang"/>
        </EnumerationDomain>
        <Documentation>Which densities: Kak and Slaney's, or Yu, Ye and Wang's high-contrast ones.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WholeExtent" command="SetWholeExtent" number_of_elements="6"
                         default_values="0 63 0 63 0 63">
        <Documentation>The index extent; the first and last index of each axis lie on the cube's faces.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Physical units per phantom unit: the volume spans [-Scale, Scale]^3.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SamplesPerAxis" command="SetSamplesPerAxis" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>Sub-samples per axis averaged in each voxel (1 = point sampling).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="TxkCarveVolume" class="vtkTxkCarveVolume" label="Txk Carve Volume">
      <Documentation short_help="An RGBA volume of a density volume carved out of a solid texture.">
        Colour from the solid texture at each voxel's position, opacity from the opacity function of
        the density; the carving function cuts away where it is negative. Only visible voxels and
        their neighbours are evaluated. Render with the Volume representation, Map Scalars off
        (IndependentComponents off), and an identity scalar opacity on the alpha component.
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
        <Documentation>The density volume (one scalar component).</Documentation>
      </InputProperty>
      <InputProperty name="Mask" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>Optional mask on the density's grid (same extent, origin and spacing; one
        scalar component): voxels where it is 0 are cut away, e.g. a segmentation.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <ProxyProperty name="SolidTexture" command="SetSolidTexture">
        <ProxyListDomain name="proxy_list">
          <Proxy group="txk_solid_textures" name="ProceduralTexture"/>
          <Proxy group="txk_solid_textures" name="Hypertexture"/>
          <Proxy group="txk_solid_textures" name="ImageSolidTexture"/>
        </ProxyListDomain>
        <Documentation>The material, evaluated in the volume's physical coordinates.</Documentation>
      </ProxyProperty>
      <ProxyProperty name="OpacityFunction" command="SetOpacityFunction">
        <ProxyListDomain name="proxy_list">
          <Proxy group="piecewise_functions" name="PiecewiseFunction"/>
        </ProxyListDomain>
        <Documentation>Opacity (0..1) as a function of the density; set its Points (x, y, 0.5, 0, ...).</Documentation>
      </ProxyProperty>
      <ProxyProperty name="CarvingFunction" command="SetCarvingFunction">
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="Plane"/>
          <Proxy group="implicit_functions" name="Box"/>
          <Proxy group="implicit_functions" name="Sphere"/>
          <Proxy group="implicit_functions" name="None"/>
        </ProxyListDomain>
        <Documentation>The carving tool: the region where it is negative (behind the plane, inside the box or sphere) is cut away.</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="CarvingEdgeWidth" command="SetCarvingEdgeWidth" number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Width of the cut's antialiasing ramp in voxels (0 = hard cut).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="EvaluateEverywhere" command="SetEvaluateEverywhere" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Evaluate the texture at every voxel (the reference the saving is measured against).</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NumberOfVoxels" command="GetNumberOfVoxels" information_only="1">
        <SimpleIdTypeInformationHelper/>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfVisibleVoxels" command="GetNumberOfVisibleVoxels" information_only="1">
        <SimpleIdTypeInformationHelper/>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfEvaluatedVoxels" command="GetNumberOfEvaluatedVoxels" information_only="1">
        <SimpleIdTypeInformationHelper/>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="TxkCarveSurface" class="vtkTxkCarveSurface" label="Txk Carve Surface">
      <Documentation short_help="The closed surface of a density volume cut by a carving tool.">
        The isosurface at IsoValue plus the cut faces where the carving function (negative = cut
        away) goes through the object, with normals. Colour it with Txk Apply Solid Texture.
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
        <Documentation>The density volume (one scalar component).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="IsoValue" command="SetIsoValue" number_of_elements="1" default_values="0.5">
        <Documentation>The density at the object's surface.</Documentation>
      </DoubleVectorProperty>
      <ProxyProperty name="CarvingFunction" command="SetCarvingFunction">
        <ProxyListDomain name="proxy_list">
          <Proxy group="implicit_functions" name="Plane"/>
          <Proxy group="implicit_functions" name="Box"/>
          <Proxy group="implicit_functions" name="Sphere"/>
          <Proxy group="implicit_functions" name="None"/>
        </ProxyListDomain>
        <Documentation>The carving tool: the region where it is negative is cut away.</Documentation>
      </ProxyProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
