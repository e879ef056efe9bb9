<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <!-- Everything of ParaView's RenderView (light kit, headlight, additional lights,
         background, annotations, selection, IceT compositing), plus the pass's settings. -->
    <RenderViewProxy name="RenderViewWithTableShading"
                     class="vtkPVRenderViewWithTableShading"
                     label="Render View (Table Shading)"
                     processes="client|renderserver|dataserver"
                     base_proxygroup="views"
                     base_proxyname="RenderView">
      <Documentation
        short_help="A render view whose opaque geometry is shaded through a table of s^n.">
        The opaque geometry is rendered with its ambient term on the GPU; the diffuse term and
        a specular term whose s^n is looked up in a table indexed by s and n are added per
        pixel on the CPU, for every light of the view, and the result is composited back with
        its depth (US patent 5,659,671).
      </Documentation>
      <IntVectorProperty name="TableShading"
                         label="Table Shading"
                         command="SetTableShading"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Shade the geometry through the table. Off: the view renders as a Render View.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SpecularModel"
                         label="Specular Model"
                         command="SetSpecularModel"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Halfway" value="0" />
          <Entry text="Reflection" value="1" />
          <Entry text="As VTK" value="2" />
        </EnumerationDomain>
        <Documentation>
          Halfway: s = N.H with H halfway between the light and the viewer, the patent's
          model. Reflection: s = R.V with R the light reflected about the normal, the model
          VTK and ParaView use with the light kit or several lights. As VTK: as VTK shades
          each frame, the halfway vector with an infinite viewer for a lone headlight, the
          reflection vector with a local viewer otherwise (Local Viewer is then not used).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TableResolution"
                         label="Table Resolution"
                         command="SetTableResolution"
                         information_property="TableResolutionInfo"
                         number_of_elements="1"
                         default_values="1024">
        <IntRangeDomain name="range" min="16" max="65536" />
        <Documentation>
          Intervals per row of the table's octave form, rounded up to a power of two. More
          intervals make specular powers below 1, and CPUs without AVX2, more accurate.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TableResolutionInfo"
                         command="GetTableResolution"
                         information_only="1"
                         number_of_elements="1"
                         default_values="1024">
        <SimpleIntInformationHelper />
      </IntVectorProperty>
      <IntVectorProperty name="LocalViewer"
                         label="Local Viewer"
                         command="SetLocalViewer"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          The vector to the viewer goes from each surface point to the eye (on, as VTK's
          light-kit shading, in parallel projection too) or is the view direction everywhere
          (off, as VTK's headlight-only shading).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TableShadedPixels"
                         command="GetTableShadedPixels"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0">
        <SimpleIntInformationHelper />
        <Documentation>
          Pixels table-shaded in the last frame.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Table Shading">
        <Property name="TableShading" />
        <Property name="SpecularModel" />
        <Property name="TableResolution" />
        <Property name="LocalViewer" />
      </PropertyGroup>
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
