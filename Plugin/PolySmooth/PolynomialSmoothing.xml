<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- vtkPolynomialSmoothingFilter: one property per setter, same names and defaults
         (Filters/vtkPolynomialSmoothingFilter.h is the reference). SetWidth(w) is a shorthand
         for StartWidth = EndWidth = w and has no property of its own. -->
    <SourceProxy name="PolynomialSmoothing"
                 class="vtkPolynomialSmoothingFilter"
                 label="Polynomial Smoothing">
      <Documentation
        short_help="Smooth a noisy surface mesh onto locally fitted polynomials, keeping character lines and the size of the part."
        long_help="Removes scanner noise from triangle meshes: every vertex moves along its median normal onto a bivariate polynomial fitted to its eroded neighbourhood.">
        Polynomial Smoothing removes geometric noise from surface meshes such as laser scans
        of body panels, castings and blades, keeping sharp character lines and the size of the
        part. Each vertex moves along its median normal onto a bivariate polynomial
        least-squares fitted in a local frame to its neighbourhood, after eroding the
        neighbours whose normals deviate from the median normal (Smoothing of Noisy Laser
        Scanner Generated Meshes Using Polynomial Fitting and Neighborhood Erosion, ASME JCISE
        2004, DOI 10.1115/1.1737381). The Preset chooses the method. Auto (the default) chooses
        every setting from the input; Strength asks for more or less smoothing and Smooth
        Border keeps or frees the border. Paper is the paper's method with its settings, and
        Robust adds normal filtering and crease handling for strong noise on sharp parts; both
        show their settings in the panel. What Auto chose (noise level, branch, kernel,
        iterations and widths) is written to the Output Messages and to the output's field
        data (AutoChoices, AutoBranch, EstimatedNoiseLevel, AutoKernelWidth, AutoWidths).
        Output port 0 (Smoothed Mesh): the input with moved points, recomputed normals and the
        point arrays Displacement (output minus input position), FitResidual (RMS residual of
        the last fit, a local noise estimate) and NeighborhoodSize (points used by the last
        fit). Output port 1 (Convergence): one row per iteration (Iteration, Width,
        MeanDisplacement, MaxDisplacement, MeanMove, MaxMove, UnmovedVertices), shown in a line
        chart view.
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
          A surface mesh (vtkPolyData) with polygons and/or triangle strips; verts and lines
          are passed through. Apply Extract Surface first to smooth the surface of another
          kind of dataset.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Preset"
                         command="SetPreset"
                         label="Preset"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper"/>
          <Entry value="1" text="Robust"/>
          <Entry value="2" text="Auto"/>
        </EnumerationDomain>
        <Documentation>
          The method. Auto (default): every setting chosen from the input; it runs a smooth
          branch (Gaussian-weighted fits to the input's positions) and a sharp branch (the
          Robust preset), keeps the one whose residual looks more like pure noise and mixes in
          some of the other. Its settings are Strength and Smooth Border. Paper: the paper's
          method and settings (cubic polynomials, 5 degrees, 10 iterations, widths 6 to 2).
          Robust: for strong noise on sharp parts (order 2, 20 iterations, widths 6 to 3,
          bilateral normal filtering, face-based connected erosion, the multi-surface update at
          creases, a final alignment and the volume restored). The panel shows the settings the
          chosen preset uses. Switching between Paper and Robust moves each of the ten
          settings in which they differ that still holds the old preset's value to the new
          one's.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="AutoStrength"
                            command="SetAutoStrength"
                            label="Strength"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0.25" max="2.0"/>
        <Documentation>
          Auto only: how much to smooth relative to what Auto estimates from the noise, 0.25
          to 2 (default 1, Auto as it chooses). Below 1 keeps more detail (and more noise),
          above 1 smooths wider (2: about twice as wide).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" value="2"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="AutoBoundarySmoothing"
                         command="SetAutoBoundarySmoothing"
                         label="Smooth Border"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Auto only: smooth the border along itself (default on); off keeps the boundary
          vertices, and those on non-manifold edges, where they are.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" value="2"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="WarnIgnoredSettings"
                         command="SetWarnIgnoredSettings"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>
          Warn of settings the preset does not use that hold something other than their default
          (a script's NumberOfIterations under Auto, a value left in a hidden setting by another
          preset).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ReportAutoChoices"
                         command="SetReportAutoChoices"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>
          Auto: write a line saying what it chose (noise level, branch, kernel, iterations and
          widths) to the Output Messages after each run.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PolynomialOrder"
                         command="SetPolynomialOrder"
                         label="Polynomial Order"
                         number_of_elements="1"
                         default_values="3">
        <IntRangeDomain name="range" min="1" max="6"/>
        <Documentation>
          Total order M of the fitted bivariate polynomial, 1 to 6 (default 3, the paper's
          choice). Surfaces that are polynomials of order M are left in place: 1 flattens like
          a Laplacian, 2 keeps quadrics, 3 keeps cubic patches and makes the mesh C2 in the
          discrete sense.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="ErosionAngle"
                            command="SetErosionAngle"
                            label="Erosion Angle"
                            number_of_elements="1"
                            default_values="5.0">
        <DoubleRangeDomain name="range" min="0.0" max="180.0"/>
        <Documentation>
          Erosion threshold in degrees, 0 to 180 (default 5, the paper's setting). A neighbour
          whose vertex normal deviates from the median normal by more than this angle is left
          out of the fit, so character lines are not smoothed over; 180 disables erosion. The
          paper's 5 degrees suits mild scanner noise; at strong noise the normals deviate
          further, erosion leaves too few neighbours and little moves: raise the angle.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfIterations"
                         command="SetNumberOfIterations"
                         label="Number Of Iterations"
                         number_of_elements="1"
                         default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Number of iterations, 0 to 1000 (default 10, as in the paper's results). 0 leaves
          every point where it is.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="StartWidth"
                         command="SetStartWidth"
                         label="Start Width"
                         number_of_elements="1"
                         default_values="6">
        <IntRangeDomain name="range" min="1" max="32"/>
        <Documentation>
          Neighbourhood width in rings (vertices joined by at most this many edges) of the
          first iteration, 1 to 32 (default 6). The width steps linearly from Start Width to
          End Width across the iterations, rounded to the nearest ring; the paper decreases it
          slowly from 6 to 2 to smooth over several length scales. Use small widths on meshes
          with details a few edges wide, larger ones on very fine meshes.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="EndWidth"
                         command="SetEndWidth"
                         label="End Width"
                         number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="1" max="32"/>
        <Documentation>
          Neighbourhood width in rings of the last iteration, 1 to 32 (default 2). Set it equal
          to Start Width for a constant width.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="BoundarySmoothing"
                         command="SetBoundarySmoothing"
                         label="Boundary Smoothing"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Move boundary vertices too (default off: they stay fixed, as in the paper's
          figures). Vertices on non-manifold edges are treated as boundary vertices.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="ConvergenceTolerance"
                            command="SetConvergenceTolerance"
                            label="Convergence Tolerance"
                            number_of_elements="1"
                            default_values="0.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="1.0"/>
        <Documentation>
          Stop early when the largest move of an iteration falls below this tolerance, in units
          of the input's mean edge length, 0 to 1 (default 0: run every iteration).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="UpdateScheme"
                         command="SetUpdateScheme"
                         label="Update Scheme"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Jacobi"/>
          <Entry value="1" text="Gauss-Seidel"/>
        </EnumerationDomain>
        <Documentation>
          How positions are updated within an iteration. Jacobi (default): every vertex from
          the positions of the previous iteration, multi-threaded, the result independent of
          the number of threads. Gauss-Seidel: the fit of each vertex sees the new positions of
          the vertices before it in point order; one thread.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="OutputPointsPrecision"
                         command="SetOutputPointsPrecision"
                         label="Output Points Precision"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
          <Entry value="2" text="Same as input"/>
        </EnumerationDomain>
        <Documentation>
          Precision of the output points (default: that of the input). The computation is in
          double precision always.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GenerateDisplacement"
                         command="SetGenerateDisplacement"
                         label="Generate Displacement"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Add the point array "Displacement" (3 components, output minus input position, in the
          units of the input coordinates). Default on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GenerateFitResidual"
                         command="SetGenerateFitResidual"
                         label="Generate Fit Residual"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Add the point array "FitResidual": RMS height residual of the vertex's last fit, in
          the units of the input coordinates, a local noise estimate (0 where no fit was made).
          Default on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GenerateNeighborhoodSize"
                         command="SetGenerateNeighborhoodSize"
                         label="Generate Neighborhood Size"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Add the point array "NeighborhoodSize": points used by the vertex's last fit after
          erosion, the vertex included (0 where no fit was made). Default on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NormalFiltering"
                         command="SetNormalFiltering"
                         label="Normal Filtering"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Bilateral filtering of the face normals before each iteration (robust path).
          Weights: face area x spatial Gaussian on the centroid distance x range Gaussian
          on the normal difference, over the faces sharing a vertex. Vertex normals,
          median normals and erosion then use the filtered normals; the fit still uses the
          positions. Default off (on in the Robust preset).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="NormalFilteringFirstPasses"
                         command="SetNormalFilteringFirstPasses"
                         label="Normal Filtering First Passes"
                         number_of_elements="1"
                         default_values="20"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Filtering passes before the first iteration, 0 to 1000 (default 20).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="NormalFilteringPasses"
                         command="SetNormalFilteringPasses"
                         label="Normal Filtering Passes"
                         number_of_elements="1"
                         default_values="5"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Filtering passes before every later iteration, 0 to 1000 (default 5).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="NormalFilteringSpatialSigma"
                            command="SetNormalFilteringSpatialSigma"
                            label="Normal Filtering Spatial Sigma"
                            number_of_elements="1"
                            default_values="1.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100.0"/>
        <Documentation>
          Width of the spatial Gaussian on the distance between face centroids, in mean
          edge lengths, 0.01 to 100 (default 1).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="NormalFilteringRangeSigma"
                            command="SetNormalFilteringRangeSigma"
                            label="Normal Filtering Range Sigma"
                            number_of_elements="1"
                            default_values="0.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="2.0"/>
        <Documentation>
          Width of the range Gaussian on |n_f - n_g| between unit face normals (a chord
          length), 0.01 to 2 (default 0.5). Smaller keeps sharper creases but also more
          noise.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="FaceBasedErosion"
                         command="SetFaceBasedErosion"
                         label="Face Based Erosion"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep neighbour j when any face incident to j has a normal within the Erosion
          Angle of the median normal, instead of testing j's vertex normal (robust path).
          Default off (on in the Robust preset).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="ConnectedErosion"
                         command="SetConnectedErosion"
                         label="Connected Erosion"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep only the neighbours reachable from the vertex through kept vertices within
          the width, so a sheet across a thin slot is not picked up (robust path). Default
          off (on in the Robust preset).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="MultiSurfaceUpdate"
                         command="SetMultiSurfaceUpdate"
                         label="Multi Surface Update"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          At creases and corners, where the filtered normals of the faces around a vertex
          fall into two or three clusters more than the Cluster Angle apart, fit one
          eroded polynomial per cluster and move the vertex to the least-squares
          intersection of their tangent planes (robust path). Default off (on in the
          Robust preset).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="ClusterAngle"
                            command="SetClusterAngle"
                            label="Cluster Angle"
                            number_of_elements="1"
                            default_values="60.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1.0" max="90.0"/>
        <Documentation>
          Angle in degrees, 1 to 90 (default 60), beyond which a face normal around a
          vertex starts a new cluster (a second surface) for the Multi Surface Update.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="MinimumClusterFaces"
                         command="SetMinimumClusterFaces"
                         label="Minimum Cluster Faces"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>
          Fewest faces around a vertex, 1 to 100 (default 2), that a second or third
          cluster of face normals needs to count as a surface in the Multi Surface
          Update. A single face whose filtered normal went to the other side of a
          nearby crease then does not pull a vertex of a flat side onto the crease.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="MaximumSurfaceMove"
                            command="SetMaximumSurfaceMove"
                            label="Maximum Surface Move"
                            number_of_elements="1"
                            default_values="2.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="100.0"/>
        <Documentation>
          Largest move to the intersection of the tangent planes, in mean edge lengths, 0
          to 100 (default 2); beyond it (nearly parallel planes, a bad fit) the single-
          surface update is used.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumErosionAngle"
                            command="SetMaximumErosionAngle"
                            label="Maximum Erosion Angle"
                            number_of_elements="1"
                            default_values="20.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="180.0"/>
        <Documentation>
          Erosion widening (robust path): when erosion leaves fewer than Minimum Points
          Per Coefficient points per polynomial coefficient, the erosion angle is doubled,
          up to this angle in degrees, 0 to 180 (default 20). At or below the Erosion
          Angle it disables the widening.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="MinimumPointsPerCoefficient"
                         command="SetMinimumPointsPerCoefficient"
                         label="Minimum Points Per Coefficient"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>
          Points per polynomial coefficient below which erosion is widened, 1 to 100
          (default 2).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="AlignmentPasses"
                         command="SetAlignmentPasses"
                         label="Alignment Passes"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Final alignment (robust path): after the last iteration, passes (0 to 1000,
          default 0; 10 in the Robust preset) of the vertex update of bilateral normal
          filtering, which moves every vertex by the mean over its faces of n (n .
          (centroid - vertex)) so that each face turns towards its filtered normal
          whatever its size; sliver triangles need it. Not rows of the convergence table.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="AlignmentRangeSigma"
                            command="SetAlignmentRangeSigma"
                            label="Alignment Range Sigma"
                            number_of_elements="1"
                            default_values="0.3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="2.0"/>
        <Documentation>
          Range sigma of the normal filtering that gives the alignment's target normals
          (Normal Filtering Passes passes), 0.01 to 2 (default 0.3): narrower than the
          iterations' so the creases stay sharp.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="AlignAlongMedianNormal"
                         command="SetAlignAlongMedianNormal"
                         label="Align Along Median Normal"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep only the part of each alignment move along the vertex's median normal
          (default on; off in the Robust preset, which measured as good or better on every
          mesh of the quality benchmark), so vertices do not slide along the surface.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="PreserveVolume"
                         command="SetPreserveVolume"
                         label="Preserve Volume"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Restore the enclosed volume of a closed input (default off; on in the Robust
          preset): after the last iteration and the alignment every vertex moves along its
          vertex normal by the one distance that gives the output the input's signed
          volume; the vertices of sliver faces stay. Ignored on open surfaces. Distributed,
          the volume is summed over all ranks.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="AutomaticParameters"
                         command="SetAutomaticParameters"
                         label="Automatic Parameters"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Choose the erosion angle from the noise level estimated by the median fit
          residual of a first, discarded robust iteration: 5 degrees up to an estimate of
          0.25 mean edge lengths, 10 at 0.35 and above (robust path). The estimate is in
          the field data EstimatedNoiseLevel. Default off.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="ResidualTolerance"
                            command="SetResidualTolerance"
                            label="Residual Tolerance"
                            number_of_elements="1"
                            default_values="0.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="1.0"/>
        <Documentation>
          Stop early when the mean fit residual of an iteration differs from the previous
          one's by less than this fraction of it, 0 to 1 (default 0: no such test).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfIterationsRun"
                         command="GetNumberOfIterationsRun"
                         information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>
          Iterations run by the last execution (fewer than Number Of Iterations when the
          Convergence Tolerance stopped it early).
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="NumberOfUnmovedVertices"
                            command="GetNumberOfUnmovedVertices"
                            information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>
          Vertices left where they were in the last iteration because no fit could be made at
          any order.
        </Documentation>
      </IdTypeVectorProperty>

      <DoubleVectorProperty name="EstimatedNoiseLevel"
                            command="GetEstimatedNoiseLevel"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          Noise level, in mean edge lengths, estimated by the last execution with Automatic
          Parameters on (0 otherwise).
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Preset">
        <Property name="Preset"/>
      </PropertyGroup>
      <PropertyGroup label="Auto">
        <Property name="AutoStrength"/>
        <Property name="AutoBoundarySmoothing"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" value="2"/>
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Polynomial Fit">
        <Property name="PolynomialOrder"/>
        <Property name="ErosionAngle"/>
        <Property name="BoundarySmoothing"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Iterations">
        <Property name="NumberOfIterations"/>
        <Property name="StartWidth"/>
        <Property name="EndWidth"/>
        <Property name="ConvergenceTolerance"/>
        <Property name="UpdateScheme"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Robust Mode">
        <Property name="NormalFiltering"/>
        <Property name="NormalFilteringFirstPasses"/>
        <Property name="NormalFilteringPasses"/>
        <Property name="NormalFilteringSpatialSigma"/>
        <Property name="NormalFilteringRangeSigma"/>
        <Property name="FaceBasedErosion"/>
        <Property name="ConnectedErosion"/>
        <Property name="MaximumErosionAngle"/>
        <Property name="MinimumPointsPerCoefficient"/>
        <Property name="MultiSurfaceUpdate"/>
        <Property name="ClusterAngle"/>
        <Property name="MinimumClusterFaces"/>
        <Property name="MaximumSurfaceMove"/>
        <Property name="AlignmentPasses"/>
        <Property name="AlignmentRangeSigma"/>
        <Property name="AlignAlongMedianNormal"/>
        <Property name="PreserveVolume"/>
        <Property name="AutomaticParameters"/>
        <Property name="ResidualTolerance"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Preset" values="0 1"/>
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="OutputPointsPrecision"/>
        <Property name="GenerateDisplacement"/>
        <Property name="GenerateFitResidual"/>
        <Property name="GenerateNeighborhoodSize"/>
      </PropertyGroup>

      <OutputPort name="Smoothed Mesh" index="0"/>
      <OutputPort name="Convergence" index="1"/>
      <Hints>
        <ShowInMenu category="PolySmooth"/>
        <View type="XYChartView" port="1"/>
        <PipelineIcon name="XYChartView" port="1"/>
        <RepresentationType view="RenderView" type="Surface" port="0"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
