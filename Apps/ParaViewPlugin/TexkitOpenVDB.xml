<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="TxkOpenVDBReader" class="vtkTxkOpenVDBReader" label="Txk OpenVDB Reader">
      <Documentation short_help="Reads one grid of an OpenVDB file, dense or as sparse bricks."
                     long_help="Reads a float, double or Vec3f grid of a .vdb file as image data or as 8x8x8 bricks.">
        Reads one grid of an OpenVDB file (.vdb). Dense gives image data over the grid's active bounding box
        (or over Region when Use Region is on), with the background in inactive voxels; only the requested
        extent is read. Sparse gives a multiblock of 8x8x8 image bricks, one per leaf node holding an active
        voxel, with the background in the field data array TxkBackground. The grid's voxel size and
        linear transform become the image's origin, spacing and direction.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .vdb file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GridNamesInfo" command="GetGridNames" information_only="1">
        <StringArrayHelper/>
      </StringVectorProperty>
      <StringVectorProperty name="GridName" command="SetGridName" number_of_elements="1" animateable="0">
        <StringListDomain name="list">
          <RequiredProperties>
            <Property name="GridNamesInfo" function="ArrayList"/>
          </RequiredProperties>
        </StringListDomain>
        <Documentation>The grid to read (the file's grids are listed by name).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutputMode" command="SetOutputMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Dense"/>
          <Entry value="1" text="Sparse"/>
        </EnumerationDomain>
        <Documentation>Dense: image data. Sparse: a multiblock of 8x8x8 bricks of the active leaf nodes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseRegion" command="SetUseRegion" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Read the index box Region instead of the active bounding box.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Region" command="SetRegion" number_of_elements="6" default_values="0 -1 0 -1 0 -1">
        <Documentation>Index box (imin imax jmin jmax kmin kmax, inclusive) read when Use Region is on.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseRegion" value="1"/>
        </Hints>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="vdb" file_description="OpenVDB volume (Texkit)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <WriterProxy name="TxkOpenVDBWriter" class="vtkTxkOpenVDBWriter" label="Txk OpenVDB Writer">
      <Documentation short_help="Writes image data, or sparse image bricks, as an OpenVDB grid.">
        Writes the point scalars of image data (any type; 1 component gives a float grid, 3 a Vec3f grid), or
        a multiblock of image bricks of one grid, as one grid of a .vdb file. Voxels within Tolerance of the
        Background are left inactive, so the file is sparse.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkImageData"/>
          <DataType value="vtkMultiBlockDataSet"/>
        </DataTypeDomain>
        <Documentation>The image data (or multiblock of sparse image bricks) to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <Documentation>The .vdb file to write.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GridName" command="SetGridName" number_of_elements="1" default_values="">
        <Documentation>The grid's name (empty: the array's name).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1" default_values="">
        <Documentation>The point array written (empty: the point scalars).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Background" command="SetBackground" number_of_elements="1" default_values="0">
        <Documentation>The grid's background (a multiblock's TxkBackground field data wins).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Voxels within this distance of the background are left inactive.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <WriterFactory extensions="vdb" file_description="OpenVDB volume (Texkit)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
