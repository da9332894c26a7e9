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
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="0 0 0">
        <Documentation>The plane's origin O, where (u, v) = (0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AxisI" command="SetAxisI" number_of_elements="3" default_values="1 0 0">
        <Documentation>The axis i: O + i has (u, v) = (1, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AxisJ" command="SetAxisJ" number_of_elements="3" default_values="0 1 0">
        <Documentation>The axis j: O + j has (u, v) = (0, 1).</Documentation>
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
      <Hints>
        <ShowInMenu category="Texkit"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
