<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- vtkSyntheticPanelSource: one property per setter, same names and defaults
         (Filters/vtkSyntheticPanelSource.h is the reference). -->
    <SourceProxy name="SyntheticPanelSource"
                 class="vtkSyntheticPanelSource"
                 label="Synthetic Panel">
      <Documentation
        short_help="A synthetic automobile body panel: two smooth polynomial patches meeting along a sharp character line, regularly triangulated, optionally noisy."
        long_help="Makes a test surface with a known answer for the smoothing and curvature filters of PolySmooth, sampled like a laser scan, with Gaussian noise along the normals.">
        Synthetic Panel generates the graph z(x, y) of two quartic polynomial patches over
        [0, W] x [0, H] (Size), joined along a straight character line slanted by 6 degrees
        across the grid, with the dihedral Character Line Angle between the patch normals. The
        grid has Resolution vertices along x and y, each square cut into two triangles along
        alternating diagonals. Noise Level adds Gaussian noise along the clean normals, in
        units of the clean mesh's mean edge length, reproducible from the Seed. Output point
        array DistanceToCharacterLine (signed distance in the xy plane from each vertex's grid
        position to the character line, positive on the upper patch) and field data
        MeanEdgeLength (of the clean panel, about 1.80 for the defaults). The defaults, with
        Noise Level 0.05, make the sample Data/panel_noisy.vtp; with Noise Level 0,
        Data/panel_clean.vtp.
      </Documentation>

      <IntVectorProperty name="Resolution"
                         command="SetResolution"
                         number_of_elements="2"
                         default_values="258 194">
        <IntRangeDomain name="range" min="2 2" max="65536 65536"/>
        <Documentation>
          Number of vertices along x and along y, each 2 to 65536 (default 258 x 194: 50052
          points, nearly square cells of about 1.56 x 1.56 for the default Size).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Size"
                            command="SetSize"
                            number_of_elements="2"
                            default_values="400.0 300.0">
        <DoubleRangeDomain name="range"/>
        <Documentation>
          Extent W x H of the panel along x and y, in model units (think millimetres; default
          400 x 300). Both must be positive, otherwise the output is empty. The whole shape
          scales with the size.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CharacterLineAngle"
                            command="SetCharacterLineAngle"
                            label="Character Line Angle"
                            number_of_elements="1"
                            default_values="20.0">
        <DoubleRangeDomain name="range" min="0.0" max="90.0"/>
        <Documentation>
          Dihedral angle of the character line in degrees, 0 to 90 (default 20): the angle
          between the normals of the two patches across the line. 0 is a tangent-continuous
          join.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="NoiseLevel"
                            command="SetNoiseLevel"
                            label="Noise Level"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="1.0"/>
        <Documentation>
          Standard deviation of the Gaussian noise along the clean normals, in units of the
          clean panel's mean edge length, 0 to 1 (default 0: a clean panel; the bundled sample
          uses 0.05).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Seed"
                         command="SetSeed"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>
          Seed of the noise, 0 to 2147483647 (default 1). The same seed gives the same panel on
          any number of threads.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutputPointsPrecision"
                         command="SetOutputPointsPrecision"
                         label="Output Points Precision"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
        </EnumerationDomain>
        <Documentation>
          Precision of the output points and of DistanceToCharacterLine (default double). The
          computation is in double precision always.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Shape">
        <Property name="Resolution"/>
        <Property name="Size"/>
        <Property name="CharacterLineAngle"/>
      </PropertyGroup>
      <PropertyGroup label="Noise">
        <Property name="NoiseLevel"/>
        <Property name="Seed"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="PolySmooth"/>
        <RepresentationType view="RenderView" type="Surface"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
