<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- vtkReflectionLinesFilter: one property per setter, same names and defaults
         (Filters/vtkReflectionLinesFilter.h is the reference). -->
    <SourceProxy name="ReflectionLines"
                 class="vtkReflectionLinesFilter"
                 label="Reflection Lines">
      <Documentation
        short_help="Simulated reflection lines (zebra stripes) of a surface mesh, to judge its smoothness."
        long_help="Draws a surface as a mirror in a room of parallel light tubes, the reflection line test of class-A surfaces such as automobile body panels: a kink in a line shows a surface that is only C1, waviness shows noise.">
        Reflection Lines adds the point arrays ReflectionStripe (0 or 1, the active scalars, so
        the output shows black and white bands), ReflectionPhase (the angle of the reflected
        view ray around the Light Direction, in stripes) and, optionally, ReflectedDirection.
        A view ray (along View Direction, or from Camera Position) is reflected about the
        normal at each point; the light lines are parallel to Light Direction, one every
        360 / Stripe Count degrees around it. Reflection lines are C(k-1) where the surface is
        Ck, so they are the paper's measure of waviness (its figures 1, 5, 6, 8 and 10). Set
        View Direction to the camera's direction of projection (View > Adjust Camera) for the
        stripes to match what the view shows. Mesh Normals show the mesh as it is, facets and
        noise included; Fitted Normals show the smooth surface the vertices lie on. For crisp
        bands at any mesh resolution colour by ReflectionPhase with a periodic black and white
        colour map and Interpolate Scalars Before Mapping on.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          A surface mesh (vtkPolyData) with polygons, or points with active point normals. The
          orientation of the normals does not matter.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="ViewMode"
                         command="SetViewMode"
                         label="View Mode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="View Direction"/>
          <Entry value="1" text="Camera Position"/>
        </EnumerationDomain>
        <Documentation>
          Where the view rays come from. View Direction (default): every ray is the View
          Direction, as in a parallel projection; a plane has one constant phase. Camera
          Position: rays from the Camera Position to each point, as in a perspective view.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ViewDirection"
                            command="SetViewDirection"
                            label="View Direction"
                            number_of_elements="3"
                            default_values="0.0 0.0 -1.0">
        <DoubleRangeDomain name="range"/>
        <Documentation>
          Direction of view, from the eye into the scene, any non-zero length (normalised;
          default (0, 0, -1), VTK's default camera). Every view ray in View Direction mode;
          with Camera Position it still orients the light frame (phase 0 is the light line
          behind the eye).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="CameraPosition"
                            command="SetCameraPosition"
                            label="Camera Position"
                            number_of_elements="3"
                            default_values="0.0 0.0 1.0">
        <DoubleRangeDomain name="range"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="ViewMode" value="1"/>
        </Hints>
        <Documentation>
          Position of the eye in world coordinates, used with View Mode Camera Position
          (default (0, 0, 1), VTK's default camera).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LightDirection"
                            command="SetLightDirection"
                            label="Light Direction"
                            number_of_elements="3"
                            default_values="1.0 0.0 0.0">
        <DoubleRangeDomain name="range"/>
        <Documentation>
          Direction of the light lines, any non-zero length (normalised; its sign only flips
          the phase); default (1, 0, 0): lines across the screen of the default camera. It must
          make at least 1 degree with the view direction.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="StripeCount"
                         command="SetStripeCount"
                         label="Stripe Count"
                         number_of_elements="1"
                         default_values="36">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>
          Number of stripes (one black and one white band each) around the light direction, 1
          to 10000 (default 36: a stripe every 10 degrees of reflected angle). A surface turning
          by an angle t turns the reflected ray by up to 2 t, so a nearly flat panel needs many
          stripes.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NormalSource"
                         command="SetNormalSource"
                         label="Normal Source"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mesh Normals"/>
          <Entry value="1" text="Fitted Normals"/>
        </EnumerationDomain>
        <Documentation>
          Which normals the rays are reflected about. Mesh Normals (default): the input's
          active point normals, else the angle-weighted vertex normals of its polygons (the
          mesh as it is). Fitted Normals: the normal of the local polynomial fit at each vertex
          (the smooth surface the vertices lie on).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FitOrder"
                         command="SetFitOrder"
                         label="Fit Order"
                         number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="1" max="6"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="NormalSource" value="1"/>
        </Hints>
        <Documentation>
          Fitted Normals only: total order of the fitted polynomial, 1 to 6 (default 2). Only
          the fit's slope is used. Order 2 shares the low noise of the plane fit; order 3 is
          more accurate on clean surfaces but noisier on noisy data at the same Fit Width, so
          raise Fit Width with it.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FitWidth"
                         command="SetFitWidth"
                         label="Fit Width"
                         number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="1" max="32"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="NormalSource" value="1"/>
        </Hints>
        <Documentation>
          Fitted Normals only: neighbourhood width in rings, 1 to 32 (default 2). Wider is
          smoother on noisy data and blurs features over more vertices.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FitErosionAngle"
                            command="SetFitErosionAngle"
                            label="Fit Erosion Angle"
                            number_of_elements="1"
                            default_values="180.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="180.0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="NormalSource" value="1"/>
        </Hints>
        <Documentation>
          Fitted Normals only: erosion threshold in degrees, 0 to 180 (default 180: no
          erosion). A neighbour whose vertex normal deviates from the median normal by more
          than this angle is left out of the fit, so the fit does not reach across a character
          line; noise makes vertex normals deviate too.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="GenerateReflectedDirection"
                         command="SetGenerateReflectedDirection"
                         label="Generate Reflected Direction"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Add the point array ReflectedDirection (3 components, the unit reflected ray).
          Default off.
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="NumberOfUndefinedPoints"
                            command="GetNumberOfUndefinedPoints"
                            information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points without a value after the last execution.</Documentation>
      </IdTypeVectorProperty>

      <IdTypeVectorProperty name="NumberOfUnfittedPoints"
                            command="GetNumberOfUnfittedPoints"
                            information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>
          Fitted Normals: vertices whose fit was refused at every order and which used their
          vertex normal instead.
        </Documentation>
      </IdTypeVectorProperty>

      <PropertyGroup label="View and Lights">
        <Property name="ViewMode"/>
        <Property name="ViewDirection"/>
        <Property name="CameraPosition"/>
        <Property name="LightDirection"/>
        <Property name="StripeCount"/>
      </PropertyGroup>
      <PropertyGroup label="Normals">
        <Property name="NormalSource"/>
        <Property name="FitOrder"/>
        <Property name="FitWidth"/>
        <Property name="FitErosionAngle"/>
      </PropertyGroup>
      <PropertyGroup label="Output Arrays">
        <Property name="GenerateReflectedDirection"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="PolySmooth"/>
        <RepresentationType view="RenderView" type="Surface"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
