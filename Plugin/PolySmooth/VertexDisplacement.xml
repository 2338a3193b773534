<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- vtkVertexDisplacementFilter: one property per setter, same names and defaults
         (Filters/vtkVertexDisplacementFilter.h is the reference). The two inputs are the
         reference (port 0) and the deformed mesh (port 1); SetReferenceConnection and
         SetDeformedConnection are the same as SetInputConnection on those ports. -->
    <SourceProxy name="VertexDisplacement"
                 class="vtkVertexDisplacementFilter"
                 label="Vertex Displacement">
      <Documentation
        short_help="How far each vertex of a deformed surface lies from a reference surface, with statistics and the change of enclosed volume."
        long_help="Compares a deformed surface (e.g. a smoothed scan) with a reference (e.g. the raw scan): per-vertex displacement, its statistics and the volume change, the measures that judge how much a smoothing moved and shrank a part.">
        Vertex Displacement copies the Deformed mesh and adds point arrays and field data. Mode
        Same Topology (default): point i of the deformed mesh is the displaced point i of the
        reference (a smoothing filter's output against its input); both need the same number of
        points. Point arrays Displacement (deformed minus reference position),
        DisplacementMagnitude and NormalDisplacement (signed component along the reference's
        angle-weighted vertex normal: positive is outwards on an outward-oriented closed
        surface, negative is shrinkage). Mode Closest Point: the meshes may differ (remeshed,
        decimated); each deformed vertex is compared with the closest point of the reference
        surface, giving SignedDistance (positive on the side the reference normals point to),
        Displacement and DisplacementMagnitude. Field data, in the units of the input
        coordinates: MeanDisplacement, RMSDisplacement, MaxDisplacement, P95Displacement (95th
        percentile by nearest rank) and, when both surfaces are closed, VolumeChangePercent.
        Points that cannot be measured get NaN. Select the reference first, then the deformed
        mesh, or set the two inputs in the dialog that Apply opens.
      </Documentation>

      <InputProperty name="Reference"
                     port_index="0"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The reference surface (input port 0), e.g. the raw scan or a smoothing filter's
          input. Not modified.
        </Documentation>
      </InputProperty>

      <InputProperty name="Deformed"
                     port_index="1"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The deformed surface (input port 1), e.g. the smoothed mesh; the output is a copy of
          it with the displacement arrays added.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Mode"
                         command="SetMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Same Topology"/>
          <Entry value="1" text="Closest Point"/>
        </EnumerationDomain>
        <Documentation>
          How deformed vertices are paired with the reference. Same Topology (default): point
          i with point i, for a filter's output against its input. Closest Point: each
          deformed vertex against the closest point of the reference surface, when the meshes
          do not share their points.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MeanDisplacement" command="GetMeanDisplacement"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Mean displacement magnitude of the last execution.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RMSDisplacement" command="GetRMSDisplacement"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Root mean square displacement magnitude of the last execution.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxDisplacement" command="GetMaxDisplacement"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Largest displacement magnitude of the last execution.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="P95Displacement" command="GetP95Displacement"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>95th percentile (nearest rank) of the displacement magnitudes.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VolumeChangePercent" command="GetVolumeChangePercent"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Change of enclosed volume in percent; NaN unless both surfaces are closed.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ReferenceVolume" command="GetReferenceVolume"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Signed volume enclosed by the reference; NaN unless it is closed.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DeformedVolume" command="GetDeformedVolume"
                            information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>Signed volume enclosed by the deformed mesh; NaN unless it is closed.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="NumberOfMeasuredPoints" command="GetNumberOfMeasuredPoints"
                            information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Points the statistics are over.</Documentation>
      </IdTypeVectorProperty>

      <Hints>
        <ShowInMenu category="PolySmooth"/>
        <RepresentationType view="RenderView" type="Surface"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
