<ServerManagerConfiguration>
  <!-- Solid textures: proxies of their own group, chosen on the filters like ParaView's implicit
       functions (Texture = 'ProceduralTexture' or 'Hypertexture'). -->
  <ProxyGroup name="txk_solid_textures">
    <Proxy name="ProceduralTexture" class="vtkTxkProceduralTexture" label="Procedural Texture">
      <Documentation short_help="Noise, fBm, turbulence, wood or marble as a solid texture.">
        A band-limited procedural solid texture: seeded gradient noise, fBm, turbulence, wood rings
        or marble stripes, coloured through a colour spline.
      </Documentation>
      <IntVectorProperty name="Pattern" command="SetPattern" number_of_elements="1" default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Noise"/>
          <Entry value="1" text="FBm"/>
          <Entry value="2" text="Turbulence"/>
          <Entry value="3" text="Wood"/>
          <Entry value="4" text="Marble"/>
        </EnumerationDomain>
        <Documentation>The material.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0">
        <Documentation>Each seed gives a different, reproducible texture.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Octaves" command="SetOctaves" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>Number of noise octaves (1..16).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Lacunarity" command="SetLacunarity" number_of_elements="1" default_values="2.0">
        <Documentation>Frequency ratio between octaves (> 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gain" command="SetGain" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="1.0"/>
        <Documentation>Amplitude ratio between octaves, in (0, 1].</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Frequency" command="SetFrequency" number_of_elements="1" default_values="1.0">
        <Documentation>Frequency of the first octave, in noise cells per texture unit.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BandLimit" command="SetBandLimit" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Fade detail finer than about twice the footprint instead of aliasing it.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="WoodCenter" command="SetWoodCenter" number_of_elements="3" default_values="0 0 0">
        <Documentation>A point on the wood's ring axis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WoodAxis" command="SetWoodAxis" number_of_elements="3" default_values="0 0 1">
        <Documentation>Direction of the ring axis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RingSpacing" command="SetRingSpacing" number_of_elements="1" default_values="0.1">
        <Documentation>Distance between rings (texture units).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RingNoise" command="SetRingNoise" number_of_elements="1" default_values="0.5">
        <Documentation>Ring perturbation, in ring spacings.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Grain" command="SetGrain" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Darkening by the fine grain along the axis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GrainFrequency" command="SetGrainFrequency" number_of_elements="1" default_values="40">
        <Documentation>Grain frequency across the axis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GrainStretch" command="SetGrainStretch" number_of_elements="1" default_values="10">
        <Documentation>How many times longer the grain is along the axis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MarbleDirection" command="SetMarbleDirection" number_of_elements="3" default_values="1 0 0">
        <Documentation>Direction across the marble's stripes.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StripeFrequency" command="SetStripeFrequency" number_of_elements="1" default_values="1">
        <Documentation>Stripes per texture unit.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MarbleStrength" command="SetMarbleStrength" number_of_elements="1" default_values="20">
        <Documentation>Turbulence amplitude of the stripes' phase (radians).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ColorPoints" command="AddColorPoint" clean_command="RemoveAllColorPoints"
                            repeat_command="1" number_of_elements_per_command="5" number_of_elements="0">
        <Documentation>Colour spline control points t, r, g, b, a (linear, in [0, 1]); none = the
          pattern's default colours.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TextureScaleAndOrigin" command="SetTextureTransformToScale" number_of_elements="4"
                            default_values="1 0 0 0">
        <Documentation>Texture coordinates = (data point - origin) x scale: scale, then the origin x y z.</Documentation>
      </DoubleVectorProperty>
    </Proxy>

    <Proxy name="Hypertexture" class="vtkTxkHypertexture" label="Hypertexture">
      <Documentation short_help="Perlin-Hoffert hypertexture: cloud, fog or fire density.">
        A density in [0, 1]: a soft ellipsoid or a constant, modulated by fBm or turbulence and shaped
        by bias and gain; colour from a density spline, alpha = density.
      </Documentation>
      <IntVectorProperty name="Preset" command="SetPreset" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cloud"/>
          <Entry value="1" text="Fog"/>
          <Entry value="2" text="Fire"/>
        </EnumerationDomain>
        <Documentation>Sets every shape and noise parameter to a preset (a ball of radius about 1 at
          the origin; place and size it with TextureScaleAndOrigin).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0">
        <Documentation>Noise seed.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BandLimit" command="SetBandLimit" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Fade octaves finer than about twice the footprint.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TextureScaleAndOrigin" command="SetTextureTransformToScale" number_of_elements="4"
                            default_values="1 0 0 0">
        <Documentation>Texture coordinates = (data point - origin) x scale: scale, then the origin x y z.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="TxkSolidTextureSource" class="vtkTxkSolidTextureSource" label="Txk Solid Texture Source">
      <Documentation short_help="Samples a solid texture into a 2D or 3D image.">
        Samples a procedural texture or hypertexture into an image (only the requested extent is
        computed); the footprint is the image spacing, so band-limited textures do not alias.
      </Documentation>
      <ProxyProperty name="Texture" command="SetTexture">
        <ProxyListDomain name="proxy_list">
          <Proxy group="txk_solid_textures" name="ProceduralTexture"/>
          <Proxy group="txk_solid_textures" name="Hypertexture"/>
          <Proxy group="txk_solid_textures" name="ImageSolidTexture"/>
        </ProxyListDomain>
        <Documentation>The solid texture to sample.</Documentation>
      </ProxyProperty>
      <IntVectorProperty name="WholeExtent" command="SetWholeExtent" number_of_elements="6"
                         default_values="0 63 0 63 0 63">
        <Documentation>Image extent (one sample thick in z for a 2D image).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="0 0 0">
        <Documentation>Position of voxel (0, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="3"
                            default_values="0.015873015873015872 0.015873015873015872 0.015873015873015872">
        <Documentation>Voxel spacing (also the sample footprint).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OutputMode" command="SetOutputMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="RGBA sRGB UChar"/>
          <Entry value="1" text="RGBA Linear Float"/>
          <Entry value="2" text="Scalar Float"/>
        </EnumerationDomain>
        <Documentation>What to store: display colour, linear colour, or the texture's scalar.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName" command="SetOutputArrayName" number_of_elements="1"
                            default_values="SolidTexture">
        <Documentation>Name of the image's point array (the active scalars).</Documentation>
      </StringVectorProperty>
      <IdTypeVectorProperty name="NumberOfEvaluatedSamples" command="GetNumberOfEvaluatedSamples" information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Samples evaluated by the last update: this process's piece only.</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="TxkApplySolidTexture" class="vtkTxkApplySolidTexture" label="Txk Apply Solid Texture">
      <Documentation short_help="Colours a dataset with a solid texture.">
        Evaluates a solid texture at every point (or cell centre), at the points themselves or at an
        ObjectCoordinates array, with a footprint from the mesh's edge lengths or a global spacing.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>The dataset to colour.</Documentation>
      </InputProperty>
      <ProxyProperty name="Texture" command="SetTexture">
        <ProxyListDomain name="proxy_list">
          <Proxy group="txk_solid_textures" name="ProceduralTexture"/>
          <Proxy group="txk_solid_textures" name="Hypertexture"/>
          <Proxy group="txk_solid_textures" name="ImageSolidTexture"/>
        </ProxyListDomain>
        <Documentation>The solid texture.</Documentation>
      </ProxyProperty>
      <StringVectorProperty name="ObjectCoordinatesArrayName" command="SetObjectCoordinatesArrayName"
                            number_of_elements="1" default_values="">
        <Documentation>A 3-component point array to evaluate at instead of the points (empty: the points).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FootprintMode" command="SetFootprintMode" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Global"/>
          <Entry value="2" text="Edge Length"/>
        </EnumerationDomain>
        <Documentation>Point sampling, SampleSpacing everywhere, or the mean adjacent edge length.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SampleSpacing" command="SetSampleSpacing" number_of_elements="1" default_values="0">
        <Documentation>The footprint for Global.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OutputAssociation" command="SetOutputAssociation" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Points"/>
          <Entry value="1" text="Cells"/>
        </EnumerationDomain>
        <Documentation>Colour the points or the cells.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputEncoding" command="SetOutputEncoding" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Linear Float"/>
          <Entry value="1" text="sRGB 8 Bit"/>
        </EnumerationDomain>
        <Documentation>Storage of the colour array.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="OutputArrayName" command="SetOutputArrayName" number_of_elements="1"
                            default_values="SolidTextureColor">
        <Documentation>Name of the colour array written.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ComputeScalar" command="SetComputeScalar" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also store the texture's scalar as SolidTextureScalar.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
