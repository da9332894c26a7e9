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
      <Hints>
        <ReaderFactory extensions="png jpg jpeg tif tiff exr hdr tx"
                       file_description="Texkit texture image (OpenImageIO)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
