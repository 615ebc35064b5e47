<ServerManagerConfiguration>
  <!-- Labels equal the proxy names: ParaView's Python names come from the labels
       (ImphotonRenderer(), not "imphoton Renderer"). -->
  <ProxyGroup name="filters">
    <SourceProxy name="ImphotonRenderer" class="vtkImphotonRenderer" label="ImphotonRenderer">
      <Documentation short_help="Luminance image (cd/m²) of the input geometry.">
        Physically based luminance image of the input geometry by imphoton (path tracing,
        photon mapping or the caustic-photon/imphoton method). Each block's material comes
        from a cell-data or field-data array (MaterialArrayName): material names, or ids into
        MaterialsJson given as an array. Output point arrays: Luminance (cd/m²), RGB and
        LuminanceStdErr; field data: the convergence log.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
      </InputProperty>
      <InputProperty name="Sun" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkTable"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Optional: an ImphotonSun table, whose sun and CIE sky light the scene.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SceneFileName" command="SetSceneFileName" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Hints><FileChooser extensions="json" file_description="imphoton scene files"/></Hints>
        <Documentation>Optional scene file for materials, lights, environment, camera and render settings; its objects are rendered too.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MaterialsJson" command="SetMaterialsJson" number_of_elements="1"
                            default_values='{"default": {"type": "diffuse", "reflectance": 0.5}}'>
        <Hints><Widget type="multi_line"/></Hints>
        <Documentation>Named materials as in the scene file's "materials" block, or an array of materials with a "name" each.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MaterialArrayName" command="SetMaterialArrayName" number_of_elements="1" default_values="Material"/>
      <StringVectorProperty name="DefaultMaterial" command="SetDefaultMaterial" number_of_elements="1" default_values="default">
        <Documentation>Material of blocks without the material array; empty: such blocks are an error.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="CameraType" command="SetCameraType" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="perspective"/>
          <Entry value="1" text="fisheye (equidistant)"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraPosition" command="SetCameraPosition" number_of_elements="3" default_values="0 -3 1"/>
      <DoubleVectorProperty name="FocalPoint" command="SetFocalPoint" number_of_elements="3" default_values="0 0 1"/>
      <DoubleVectorProperty name="ViewUp" command="SetViewUp" number_of_elements="3" default_values="0 0 1"/>
      <DoubleVectorProperty name="ViewAngle" command="SetViewAngle" number_of_elements="1" default_values="40">
        <DoubleRangeDomain name="range" min="0.001" max="360"/>
        <Documentation>Vertical field of view in degrees (fisheye: the full angle of the image circle).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Width" command="SetWidth" number_of_elements="1" default_values="320">
        <IntRangeDomain name="range" min="0" max="16384"/>
      </IntVectorProperty>
      <IntVectorProperty name="Height" command="SetHeight" number_of_elements="1" default_values="240">
        <IntRangeDomain name="range" min="0" max="16384"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="PointLights" command="AddPointLight" clean_command="RemoveAllPointLights"
                            repeat_command="1" number_of_elements_per_command="4" use_index="0"
                            number_of_elements="0">
        <Documentation>Point lights, four numbers each: x, y, z (m) and luminous intensity (cd).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SkyLuminance" command="SetSkyLuminance" number_of_elements="1" default_values="1000">
        <Documentation>A uniform sky of this luminance (cd/m²); 0: none. The default lights a freshly applied filter.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="auto">
        <StringListDomain name="list">
          <String value="auto"/><String value="pt"/><String value="pm"/><String value="cpim"/>
        </StringListDomain>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimeBudget" command="SetTimeBudget" number_of_elements="1" default_values="10">
        <Documentation>Wall-time budget in seconds; negative: the scene file's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetError" command="SetTargetError" number_of_elements="1" default_values="0.05">
        <Documentation>Stop at this estimated relative error (0.05 = 5 %); negative: the scene file's.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Phases" command="SetPhases" number_of_elements="1" default_values="-1">
        <Documentation>Total number of phases; negative: the scene file's.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SamplesPerPhase" command="SetSamplesPerPhase" number_of_elements="1" default_values="-1"/>
      <IntVectorProperty name="SamplesPerPixel" command="SetSamplesPerPixel" number_of_elements="1" default_values="-1">
        <Documentation>Stop after this many samples per pixel in total; negative: the scene file's.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="LightPathsPerPhase" command="SetLightPathsPerPhase" number_of_elements="1" default_values="-1">
        <Documentation>pm and cpim: light paths per phase; 0: balanced every phase; negative: the scene file's.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="-1"/>
      <IntVectorProperty name="Threads" command="SetThreads" number_of_elements="1" default_values="0"/>
      <IntVectorProperty name="SplitPhasesAcrossProcesses" command="SetSplitPhasesAcrossProcesses"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Under MPI, each rank renders its share of the phases and rank 0 merges them.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="imphoton"/></Hints>
    </SourceProxy>

    <SourceProxy name="ImphotonGlare" class="vtkImphotonGlare" label="ImphotonGlare">
      <Documentation short_help="DGP, UGR, DGI and veiling luminance of a fisheye luminance image."/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
      </InputProperty>
      <OutputPort name="Metrics" index="0"/>
      <OutputPort name="Sources" index="1"/>
      <StringVectorProperty name="LuminanceArrayName" command="SetLuminanceArrayName" number_of_elements="1" default_values="Luminance"/>
      <IntVectorProperty name="Projection" command="SetProjection" number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="from the image"/>
          <Entry value="0" text="equidistant"/>
          <Entry value="1" text="equisolid"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="FieldOfView" command="SetFieldOfView" number_of_elements="1" default_values="0"/>
      <DoubleVectorProperty name="Threshold" command="SetThreshold" number_of_elements="1" default_values="2000"/>
      <DoubleVectorProperty name="ThresholdFactor" command="SetThresholdFactor" number_of_elements="1" default_values="0"/>
      <DoubleVectorProperty name="Age" command="SetAge" number_of_elements="1" default_values="25"/>
      <DoubleVectorProperty name="Pigmentation" command="SetPigmentation" number_of_elements="1" default_values="1"/>
      <Hints><ShowInMenu category="imphoton"/></Hints>
    </SourceProxy>

    <SourceProxy name="ImphotonContrast" class="vtkImphotonContrast" label="ImphotonContrast">
      <Documentation short_help="Contrast and visibility level of a target against its background."/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="LuminanceArrayName" command="SetLuminanceArrayName" number_of_elements="1" default_values="Luminance"/>
      <StringVectorProperty name="TargetArrayName" command="SetTargetArrayName" number_of_elements="1" default_values="Target"/>
      <StringVectorProperty name="BackgroundArrayName" command="SetBackgroundArrayName" number_of_elements="1" default_values="Background"/>
      <IntVectorProperty name="TargetBox" command="SetTargetBox" number_of_elements="4" default_values="0 -1 0 -1"/>
      <IntVectorProperty name="BackgroundBox" command="SetBackgroundBox" number_of_elements="4" default_values="0 -1 0 -1"/>
      <DoubleVectorProperty name="PixelSolidAngle" command="SetPixelSolidAngle" number_of_elements="1" default_values="0"/>
      <DoubleVectorProperty name="VeilingLuminance" command="SetVeilingLuminance" number_of_elements="1" default_values="0"/>
      <DoubleVectorProperty name="Age" command="SetAge" number_of_elements="1" default_values="23"/>
      <DoubleVectorProperty name="ExposureTime" command="SetExposureTime" number_of_elements="1" default_values="2"/>
      <DoubleVectorProperty name="RequiredVisibilityLevel" command="SetRequiredVisibilityLevel" number_of_elements="1" default_values="1"/>
      <Hints><ShowInMenu category="imphoton"/></Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="ImphotonSun" class="vtkImphotonSun" label="ImphotonSun">
      <Documentation short_help="Sun position and daylight illuminances for a site and a time (NREL SPA)."/>
      <DoubleVectorProperty name="Latitude" command="SetLatitude" number_of_elements="1" default_values="48.137"/>
      <DoubleVectorProperty name="Longitude" command="SetLongitude" number_of_elements="1" default_values="11.575"/>
      <DoubleVectorProperty name="Elevation" command="SetElevation" number_of_elements="1" default_values="520"/>
      <DoubleVectorProperty name="Pressure" command="SetPressure" number_of_elements="1" default_values="1013.25"/>
      <DoubleVectorProperty name="Temperature" command="SetTemperature" number_of_elements="1" default_values="12"/>
      <DoubleVectorProperty name="DeltaT" command="SetDeltaT" number_of_elements="1" default_values="69.2"/>
      <StringVectorProperty name="Time" command="SetTime" number_of_elements="1" default_values="2026-06-21T12:00:00+02:00"/>
      <StringVectorProperty name="EndTime" command="SetEndTime" number_of_elements="1" default_values=""/>
      <DoubleVectorProperty name="TimeStep" command="SetTimeStep" number_of_elements="1" default_values="60"/>
      <StringVectorProperty name="Sky" command="SetSky" number_of_elements="1" default_values="cie-clear">
        <StringListDomain name="list">
          <String value="cie-clear"/><String value="cie-intermediate"/><String value="cie-overcast"/>
        </StringListDomain>
      </StringVectorProperty>
      <DoubleVectorProperty name="Turbidity" command="SetTurbidity" number_of_elements="1" default_values="2.5"/>
      <Hints><ShowInMenu category="imphoton"/></Hints>
    </SourceProxy>
    <SourceProxy name="ImphotonStudy" class="vtkImphotonStudy" label="ImphotonStudy">
      <Documentation short_help="Runs a HUD study file: one row of metrics per condition, images in OutputDirectory."/>
      <StringVectorProperty name="StudyFileName" command="SetStudyFileName" number_of_elements="1">
        <FileListDomain name="files"/>
      </StringVectorProperty>
      <StringVectorProperty name="OutputDirectory" command="SetOutputDirectory" number_of_elements="1" default_values=""/>
      <DoubleVectorProperty name="TimeBudget" command="SetTimeBudget" number_of_elements="1" default_values="-1">
        <Documentation>Seconds per condition (view and fisheye); 0 or negative: the study's.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values=""/>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="-1"/>
      <IntVectorProperty name="Threads" command="SetThreads" number_of_elements="1" default_values="0"/>
      <Hints><ShowInMenu category="imphoton"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
