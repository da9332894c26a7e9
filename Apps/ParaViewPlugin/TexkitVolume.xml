<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TxkProbeVolumeTexture" class="vtkTxkProbeVolumeTexture" label="Txk Probe Volume Texture">
      <Documentation short_help="Samples a 3D volume texture at the points of any dataset, optionally through a 3D mip pyramid."
                     long_help="Samples a dense or sparse volume (second input) at every point of the first input with nearest, trilinear or mip-mapped trilinear filtering and per-axis wrap modes.">
        Samples the volume (second input: image data with 1 to 4 components of any type, origin,
        spacing and direction honoured, or the bricked multiblock of the Texkit OpenVDB reader) at
        every point of the first input and adds the result as a float point array. Mip trilinear
        picks a level of a 3D mip pyramid from each point's footprint (a global sample spacing, a
        per-point spacing array or a per-point 9-component Jacobian) and blends the two nearest
        levels; only the 8x8x8 bricks the points reach are built. The output's field data reports
        the bricks, voxels and bytes each pyramid level built.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>The dataset whose points are sampled (a surface, another volume, points).</Documentation>
      </InputProperty>
      <InputProperty name="Volume" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkImageData"/>
          <DataType value="vtkMultiBlockDataSet"/>
        </DataTypeDomain>
        <Documentation>The volume texture: image data, or the sparse bricks of the Texkit OpenVDB reader.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest"/>
          <Entry value="1" text="Trilinear"/>
          <Entry value="2" text="Mip trilinear"/>
        </EnumerationDomain>
        <Documentation>Nearest voxel, trilinear in the volume itself, or trilinear in the two 3D mip levels the footprint asks for, blended.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WrapX" command="SetWrapX" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Repeat"/>
          <Entry value="2" text="Mirror"/>
          <Entry value="3" text="Border"/>
        </EnumerationDomain>
        <Documentation>What happens outside the volume along its first (i) axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WrapY" command="SetWrapY" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Repeat"/>
          <Entry value="2" text="Mirror"/>
          <Entry value="3" text="Border"/>
        </EnumerationDomain>
        <Documentation>What happens outside the volume along its second (j) axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WrapZ" command="SetWrapZ" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Repeat"/>
          <Entry value="2" text="Mirror"/>
          <Entry value="3" text="Border"/>
        </EnumerationDomain>
        <Documentation>What happens outside the volume along its third (k) axis.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BorderValue" command="SetBorderValue" number_of_elements="4"
                            default_values="0 0 0 0">
        <Documentation>The value of the Border wrap mode and of non-finite points (first components used).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FootprintSource" command="SetFootprintSource" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Sample spacing"/>
          <Entry value="1" text="Spacing array"/>
          <Entry value="2" text="Jacobian array"/>
        </EnumerationDomain>
        <Documentation>Where the Mip trilinear footprint comes from: the global Sample Spacing, a 1-component point array of per-point spacings, or a 9-component point array with the world-space Jacobian (row by row; each column one footprint edge).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SampleSpacing" command="SetSampleSpacing" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The distance between samples in world units (Sample spacing footprint); 0 samples level 0.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="FootprintArrayName" command="SetFootprintArrayName"
                            number_of_elements="1" default_values="">
        <Documentation>The point array of the Spacing array or Jacobian array footprint.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="LodBias" command="SetLodBias" number_of_elements="1" default_values="0">
        <Documentation>Added to the level of detail: positive blurs, negative sharpens.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="OutputArrayName" command="SetOutputArrayName" number_of_elements="1"
                            default_values="VolumeTexture">
        <Documentation>Name of the sampled point array.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <!-- A 3D image as a solid texture (vtkTxkImageSolidTexture, Filters/Volume); listed on the
       procedural and carving filters' Texture properties. -->
  <ProxyGroup name="txk_solid_textures">
    <Proxy name="ImageSolidTexture" class="vtkTxkImageSolidTexture" label="Image Solid Texture">
      <Documentation short_help="A 3D image (1, 3 or 4 components) as a mip-filtered solid texture.">
        Texture space is the image's world space. One component: the value, coloured grey over the
        image's range; three or four: RGB(A), unsigned char decoded from sRGB. Lookups are trilinear
        on a lazy 3D mip pyramid chosen by the footprint; every axis repeats by default.
      </Documentation>
      <ProxyProperty name="Image" command="SetImageSource">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <Documentation>The source or filter whose first output (a vtkImageData) is the texture.</Documentation>
      </ProxyProperty>
      <IntVectorProperty name="Wrap" command="SetWrap" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Repeat"/>
          <Entry value="2" text="Mirror"/>
          <Entry value="3" text="Border"/>
        </EnumerationDomain>
        <Documentation>Wrap mode of all three axes (Repeat tiles space with the image).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Filter" command="SetFilter" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest"/>
          <Entry value="1" text="Trilinear"/>
          <Entry value="2" text="Mip Trilinear"/>
        </EnumerationDomain>
        <Documentation>Mip Trilinear averages over the footprint; the others ignore it.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LodBias" command="SetLodBias" number_of_elements="1" default_values="0">
        <Documentation>Added to log2(footprint in voxels): negative is sharper.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ColorEncoding" command="SetColorEncoding" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Linear"/>
          <Entry value="2" text="sRGB"/>
        </EnumerationDomain>
        <Documentation>Colour images: Automatic decodes sRGB for unsigned char only.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ValueRange" command="SetValueRange" number_of_elements="2" default_values="0 0">
        <Documentation>One-component images: values shown black and white (min >= max: the image's range).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TextureScaleAndOrigin" command="SetTextureTransformToScale" number_of_elements="4"
                            default_values="1 0 0 0">
        <Documentation>Texture coordinates = (data point - origin) x scale: scale, then the origin x y z.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
