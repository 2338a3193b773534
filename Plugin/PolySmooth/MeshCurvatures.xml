<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- vtkMeshCurvatures: one property per setter, same names and defaults
         (Filters/vtkMeshCurvatures.h is the reference). -->
    <SourceProxy name="MeshCurvatures"
                 class="vtkMeshCurvatures"
                 label="Mesh Curvatures">
      <Documentation
        short_help="Mean, Gaussian and principal curvatures of a surface mesh, from the 1-ring or from a local polynomial fit."
        long_help="Estimates curvature at every point of a polygonal surface, the measure the polynomial smoothing paper judges its results by (its mean curvature plots).">
        Mesh Curvatures adds the point arrays Mean_Curvature (H, the active scalars, so the
        output is coloured by it), Gauss_Curvature (K), Maximum_Curvature and
        Minimum_Curvature (k_max &gt;= k_min), Maximum_Direction and Minimum_Direction (unit
        principal directions, Fitted method only) and BoundaryVertex (1 where the faces around
        a point do not form one closed fan). Units: 1/length for H and k, 1/length^2 for K.
        Signs follow the polygon orientation: with normals pointing out of a sphere of radius
        R, H = 1/R &gt; 0. Fitted (default): the local polynomial fit of the paper's section
        5 over Fit Width rings, robust on scans, defined on boundaries too. One Ring: the
        cotangent and angle-deficit operators of Meyer, Desbrun, Schroder and Barr (2003) over
        the 1-ring only, which show every bump of the mesh as the paper's curvature plots do;
        NaN on boundary vertices. Undefined values are NaN (painted with the colour map's NaN
        colour), never a made-up number. The mesh must be consistently oriented.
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
          A consistently oriented surface mesh (vtkPolyData) with polygons and/or triangle
          strips; verts and lines are ignored.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Method"
                         command="SetMethod"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="One Ring"/>
          <Entry value="1" text="Fitted"/>
        </EnumerationDomain>
        <Documentation>
          How curvature is estimated. Fitted (default): the local polynomial fit, robust on
          scans. One Ring: the discrete 1-ring operators, which show the noise of the mesh as
          the paper's curvature plots do.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FitOrder"
                         command="SetFitOrder"
                         label="Fit Order"
                         number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="2" max="4"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="1"/>
        </Hints>
        <Documentation>
          Fitted only: total order of the fitted polynomial, 2 to 4 (default 2, the classic
          quadric fit). Higher orders follow the surface more closely on fine meshes but need
          more neighbours (10 for order 3, 15 for order 4) and are more sensitive to noise.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FitWidth"
                         command="SetFitWidth"
                         label="Fit Width"
                         number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="1" max="8"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="1"/>
        </Hints>
        <Documentation>
          Fitted only: neighbourhood width in rings, 1 to 8 (default 2). Wider averages noise
          out and blurs detail: the values are those of the surface smoothed over about Fit
          Width edge lengths.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ErosionAngle"
                            command="SetErosionAngle"
                            label="Erosion Angle"
                            number_of_elements="1"
                            default_values="180.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="180.0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="1"/>
        </Hints>
        <Documentation>
          Fitted only: erosion threshold in degrees, 0 to 180 (default 180: no erosion). A
          neighbour whose vertex normal deviates from the median normal by more than this
          angle is left out of the fit. A curvature plot should show the high curvature of
          character lines, and normals legitimately differ by several degrees on a strongly
          curved surface, so keep 180 unless one-sided curvatures next to sharp edges are
          wanted (e.g. 30).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="GeneratePrincipalCurvatures"
                         command="SetGeneratePrincipalCurvatures"
                         label="Generate Principal Curvatures"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Add the point arrays Maximum_Curvature and Minimum_Curvature (1/length). Default on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GeneratePrincipalDirections"
                         command="SetGeneratePrincipalDirections"
                         label="Generate Principal Directions"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="1"/>
        </Hints>
        <Documentation>
          Fitted only: add the point arrays Maximum_Direction and Minimum_Direction, unit
          tangent directions of k_max and k_min (arbitrary at umbilics). Default on.
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="NumberOfBoundaryVertices"
                            command="GetNumberOfBoundaryVertices"
                            information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points flagged in BoundaryVertex by the last execution.</Documentation>
      </IdTypeVectorProperty>

      <IdTypeVectorProperty name="NumberOfUndefinedVertices"
                            command="GetNumberOfUndefinedVertices"
                            information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points whose curvatures are NaN after the last execution.</Documentation>
      </IdTypeVectorProperty>

      <PropertyGroup label="Estimate">
        <Property name="Method"/>
        <Property name="FitOrder"/>
        <Property name="FitWidth"/>
        <Property name="ErosionAngle"/>
      </PropertyGroup>
      <PropertyGroup label="Output Arrays">
        <Property name="GeneratePrincipalCurvatures"/>
        <Property name="GeneratePrincipalDirections"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="PolySmooth"/>
        <RepresentationType view="RenderView" type="Surface"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
