<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="TxkImageReader" class="vtkTxkImageReader" label="Txk Image Reader">
      <Documentation short_help="Reads a texture image through OpenImageIO."
                     long_help="Reads PNG, JPEG, TIFF, OpenEXR, HDR and other images through OpenImageIO.">
        Reads a texture image (PNG, JPEG, TIFF, OpenEXR, Radiance HDR, ...) through OpenImageIO into
        image data with 1 to 4 components, 8-bit, 16-bit or float; the file's colour space is recorded in
        the field data arrays ColorSpace and IsSRGB.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The image file to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MipLevel" command="SetMipLevel" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The mip level read from a mip-mapped file (.tx, or OpenEXR/TIFF written by
          maketx or oiiotool -otex): 0 is the full resolution, each level halves it. A level the
          file does not have is an error.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfMipLevels" command="GetNumberOfMipLevels" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>How many mip levels the file has (1 for a plain image).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ColorSpace" command="GetColorSpace" information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>The colour space the file declares ("sRGB", "Linear", ...; empty if none).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="png jpg jpeg tif tiff exr hdr tx"
                       file_description="Texkit texture image (OpenImageIO)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
