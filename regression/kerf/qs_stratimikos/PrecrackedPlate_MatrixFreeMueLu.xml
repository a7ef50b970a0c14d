<ParameterList>
  <Parameter name="Verbose" type="bool" value="false"/>

  <ParameterList name="Discretization">
    <Parameter name="Type" type="string" value="Exodus" />
    <Parameter name="Input Mesh File" type="string" value="../../peridigm/PrecrackedPlate/Plate.g"/>
    <ParameterList name="Bond Filters">
      <ParameterList name="My First Bond Filter">
        <Parameter name="Type" type="string" value="Rectangular_Plane"/>
        <Parameter name="Normal_X" type="double" value="0.0"/>
        <Parameter name="Normal_Y" type="double" value="1.0"/>
        <Parameter name="Normal_Z" type="double" value="0.0"/>
        <Parameter name="Lower_Left_Corner_X" type="double" value="-10.0"/>
        <Parameter name="Lower_Left_Corner_Y" type="double" value="0.0"/>
        <Parameter name="Lower_Left_Corner_Z" type="double" value="-10.0"/>
        <Parameter name="Bottom_Unit_Vector_X" type="double" value="1.0"/>
        <Parameter name="Bottom_Unit_Vector_Y" type="double" value="0.0"/>
        <Parameter name="Bottom_Unit_Vector_Z" type="double" value="0.0"/>
        <Parameter name="Bottom_Length" type="double" value="10"/>
        <Parameter name="Side_Length" type="double" value="20"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Materials">
    <ParameterList name="My Material">
      <Parameter name="Material Model" type="string" value="Elastic"/>
      <Parameter name="Density" type="double" value="8.0"/>
      <Parameter name="Bulk Modulus" type="double" value="1.500e12"/>
      <Parameter name="Shear Modulus" type="double" value="6.923e11"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Blocks">
    <ParameterList name="My Block">
      <Parameter name="Block Names" type="string" value="block_1"/>
      <Parameter name="Material" type="string" value="My Material"/>
      <Parameter name="Horizon" type="double" value="3.015"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Boundary Conditions">
    <!-- Pull to 1% strain -->
    <ParameterList name="Prescribed Displacement Bottom">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="nodelist_1"/>
      <Parameter name="Coordinate" type="string" value="y"/>
      <Parameter name="Value" type="string" value="y*0.01*t"/>
    </ParameterList>
    <ParameterList name="Prescribed Displacement Top">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="nodelist_2"/>
      <Parameter name="Coordinate" type="string" value="y"/>
      <Parameter name="Value" type="string" value="y*0.01*t"/>
    </ParameterList>
    <!-- Elliminate rigid body modes -->
    <ParameterList name="Prescribed Displacement Fix Rigid Body Motion In Z">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="nodelist_3"/>
      <Parameter name="Coordinate" type="string" value="z"/>
      <Parameter name="Value" type="string" value="0.0"/>
    </ParameterList>
    <ParameterList name="Prescribed Displacement Fix Rigid Body Motion In X">
      <Parameter name="Type" type="string" value="Prescribed Displacement"/>
      <Parameter name="Node Set" type="string" value="nodelist_4"/>
      <Parameter name="Coordinate" type="string" value="x"/>
      <Parameter name="Value" type="string" value="0.0"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Solver">
    <Parameter name="Verbose" type="bool" value="false"/>
    <Parameter name="Initial Time" type="double" value="0.0"/>
    <Parameter name="Final Time" type="double" value="1.0"/> 
    <ParameterList name="QuasiStatic">
      <Parameter name="Number of Load Steps" type="int" value="1"/>
      <Parameter name="Absolute Tolerance" type="double" value="1.0"/>
      <Parameter name="Maximum Solver Iterations" type="int" value="10"/>
      <Parameter name="Kerf Tangent" type="string" value="Matrix-Free"/>
      <Parameter name="Kerf Preconditioner" type="string" value="MueLu"/>
      <!-- MueLu on the bonds' spring stiffness, CG on the matrix-free tangent: about 52 iterations per solve; Jacobi does not converge in 60 (a fallback cannot pass) -->
      <Parameter name="Belos Maximum Iterations" type="int" value="60"/>
    </ParameterList>
  </ParameterList>

  <ParameterList name="Output">
    <Parameter name="Output File Type" type="string" value="ExodusII"/>
    <Parameter name="Output Format" type="string" value="BINARY"/>
    <Parameter name="Output Filename" type="string" value="PrecrackedPlate_MatrixFreeMueLu"/>
    <Parameter name="Output Frequency" type="int" value="1"/>
    <Parameter name="Parallel Write" type="bool" value="true"/>
    <ParameterList name="Output Variables">
      <Parameter name="Displacement" type="bool" value="true"/>
      <Parameter name="Velocity" type="bool" value="true"/>
      <Parameter name="Element_Id" type="bool" value="true"/>
      <Parameter name="Proc_Num" type="bool" value="true"/>
      <Parameter name="Dilatation" type="bool" value="true"/>
      <Parameter name="Force_Density" type="bool" value="true"/>
      <Parameter name="Force" type="bool" value="true"/>
      <Parameter name="Volume" type="bool" value="true"/>
      <Parameter name="Number_Of_Neighbors" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>

</ParameterList>
