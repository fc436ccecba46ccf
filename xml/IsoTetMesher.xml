<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="IsoTetMesher" class="vtkIsoTetMesher" label="Isotropic Tet Mesher">
      <Documentation
        long_help="Isotropic tetrahedral mesh of the volume bounded by a closed triangle surface."
        short_help="Tetrahedralize a closed surface with sharp features.">
        Meshes the volume bounded by a closed, 2-manifold, self-intersection free triangle
        surface with IsoTet: Delaunay refinement interleaved with Natural-ODT optimization,
        then sliver perturbation. Line and polyline cells of the input tag sharp edges;
        without any, sharp edges are detected with the feature angle. Nested closed
        components bound several sub-domains or cavities. Polygons and triangle strips are
        triangulated with a warning. Outputs: "Tetrahedra" (cell arrays SubdomainId,
        MinDihedralAngle and MaxDihedralAngle in degrees, RadiusEdgeRatio; point arrays Dimension 0 feature
        vertex / 1 crease / 2 surface / 3 interior and FeatureIndex; run statistics in field
        data), "Boundary" (the restricted boundary triangles with PatchId) and "Surface
        Features" (the analysed input: triangles with PatchId, one polyline per crease with
        CreaseId, one vertex per feature vertex with FeatureKind 0 corner, 1 dart, 2 tip,
        3 cusp; each array is -1 on the other cell types; counts in field data). Surface
        Features is filled even when meshing fails or is turned off. With Repair Input, it
        shows the repaired surface, the one that was meshed.
      </Documentation>

      <OutputPort name="Tetrahedra" index="0" id="port0" />
      <OutputPort name="Boundary" index="1" id="port1" />
      <OutputPort name="Surface Features" index="2" id="port2" />

      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="feature_vertex_array" attribute_type="point"
          number_of_components="1" optional="1" />
        <InputArrayDomain name="patch_id_array" attribute_type="cell"
          number_of_components="1" optional="1" />
        <Documentation>
          The closed triangle surface to mesh, with optional line cells tagging sharp edges.
        </Documentation>
      </InputProperty>

      <InputProperty name="SizingField" port_index="1" command="SetInputConnection"
        label="Sizing Field">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Documentation>
          Optional dataset whose arrays give the local maximum edge length and approximation
          error. It is probed at the points where the mesher evaluates the criteria;
          outside its cells the value at the closest point (or cell) is used.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>

      <DoubleVectorProperty name="MaxEdgeLength" label="Max Edge Length"
        command="SetMaxEdgeLength" number_of_elements="1" default_values="0">
        <BoundsDomain name="bounds" mode="scaled_extent" scale_factor="0.05">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>
          Sizing: the longest edge wanted, in the input's units. The default is 5% of the
          input's largest extent; 0 means automatic (5% of the bounding-box diagonal).
          The sizing array overrides it where the sizing field is given.
        </Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="SizingArray" label="Sizing Array"
        command="SetSizingArrayName" number_of_elements="1" default_values="">
        <Documentation>
          Name of the Sizing Field's point or cell array holding the maximum edge length
          (positive values). Empty: use Max Edge Length everywhere. Connect the Sizing Field
          with Edit > Change Input.
        </Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="ApproximationError" label="Approximation Error"
        command="SetApproximationError" number_of_elements="1" default_values="0">
        <BoundsDomain name="bounds" mode="scaled_extent" scale_factor="0.002">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>
          Largest distance allowed between the boundary facets and the input surface, in the
          input's units. The default is 0.2% of the input's largest extent; 0 means
          automatic (0.2% of the bounding-box diagonal).
        </Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="ApproximationArray" label="Approximation Array"
        command="SetApproximationArrayName" number_of_elements="1" default_values=""
        panel_visibility="advanced">
        <Documentation>
          Name of the Sizing Field's point or cell array holding the approximation error
          (positive values). Empty: use Approximation Error everywhere.
        </Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="FacetShapeBound" label="Facet Shape Bound"
        command="SetFacetShapeBound" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="1" max="10" />
        <Documentation>
          Largest radius-edge ratio (circumradius over shortest edge) of boundary facets.
          At least 1; 2 guarantees termination.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TetShapeBound" label="Tet Shape Bound"
        command="SetTetShapeBound" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="1" max="10" />
        <Documentation>
          Largest radius-edge ratio of tetrahedra. At least 1; 2 guarantees termination.
          Slivers can satisfy it: Perturb Slivers removes them.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="PreserveTopology" label="Preserve Topology"
        command="SetPreserveTopology" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep refining until the boundary mesh has the topology of the input surface
          (every patch, crease and feature vertex is represented).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ManifoldBoundary" label="Manifold Boundary"
        command="SetManifoldBoundary" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep refining until the boundary mesh is 2-manifold: every boundary vertex has a
          topological-disk neighbourhood.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FeatureAngle" label="Feature Angle"
        command="SetFeatureAngle" number_of_elements="1" default_values="60">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>
          Surface edges whose adjacent triangles' normals differ by more than this angle
          (degrees) are sharp. Used only when the input has no line cells.
        </Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="FeatureVertexArray" label="Feature Vertex Array"
        command="SetInputArrayToProcess" number_of_elements="5"
        element_types="0 0 0 0 2" default_values="0" panel_visibility="advanced">
        <ArrayListDomain name="array_list" input_domain_name="feature_vertex_array"
          none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Point array whose nonzero values mark tip and cusp vertices: features that the
          number of incident sharp edges cannot reveal. None: no user feature vertices.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="PatchIdArray" label="Patch Id Array"
        command="SetInputArrayToProcess" number_of_elements="5"
        element_types="0 0 0 0 2" default_values="1" panel_visibility="advanced">
        <ArrayListDomain name="array_list" input_domain_name="patch_id_array"
          none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Cell array of integer patch ids for the triangles. None: patches are the surface
          regions bounded by creases.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="Optimizer" command="SetOptimizer" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="1" text="Natural ODT" />
          <Entry value="2" text="Lloyd" />
        </EnumerationDomain>
        <Documentation>
          Vertex optimization interleaved with refinement. Natural ODT (the paper's) moves
          vertices to improve tetrahedra and boundary facets; Lloyd moves them to the
          centroids of their Voronoi cells; None refines only.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OptimizationIterations" label="Optimization Iterations"
        command="SetOptimizationIterations" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>
          Optimizer passes after each refinement batch. 0: optimize only once the criteria
          hold (Final Optimization Iterations).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Optimizer" value="0" inverse="1" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="FinalOptimizationIterations"
        label="Final Optimization Iterations" command="SetFinalOptimizationIterations"
        number_of_elements="1" default_values="30">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Optimizer passes once the refinement criteria hold (again if refinement has to
          repair what they broke); the optimizer stops earlier when its vertex moves become
          tiny.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Optimizer" value="0" inverse="1" />
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="LockingInterval" label="Locking Interval"
        command="SetLockingInterval" number_of_elements="2" default_values="45 95"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0" max="180 180" />
        <Documentation>
          Dihedral angles (degrees: minimum, then maximum) of an "excellent" tetrahedron.
          The optimizer no longer moves a vertex whose tetrahedra are all excellent, which
          saves time on the parts of the mesh that are already good. The minimum must be
          below the maximum; otherwise meshing reports an error.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Optimizer" value="0" inverse="1" />
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SizingGradation" label="Sizing Gradation"
        command="SetSizingGradation" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="10" />
        <Documentation>
          K of the K-Lipschitz sizing function that Natural ODT optimizes for: how fast the
          target edge length may change with distance. Used by the optimizer only, not by
          the refinement criteria.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="Optimizer" value="0" inverse="1" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="PerturbSlivers" label="Perturb Slivers"
        command="SetPerturbSlivers" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          After refinement and optimization, move vertices of slivers (flat tetrahedra)
          along the circumradius and volume gradients, accepting moves that reduce the
          slivers around them.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SliverBound" label="Sliver Bound"
        command="SetSliverBound" number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="60" />
        <Documentation>
          A tetrahedron with a dihedral angle under this bound (degrees) is a sliver, which
          the perturbation tries to remove. Higher bounds ask for more and take longer.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="PerturbSlivers" value="0" inverse="1" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaxPerturbationRounds" label="Max Perturbation Rounds"
        command="SetMaxPerturbationRounds" number_of_elements="1" default_values="20"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          The perturbation passes over the slivers left at most this many times.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="PerturbSlivers" value="0" inverse="1" />
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="MaxVertices" label="Max Vertices"
        command="SetMaxVertices" number_of_elements="1" default_values="1000000"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="8" max="10000000" />
        <Documentation>
          Refinement stops with a warning when the mesh reaches this many vertices.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaxRounds" label="Max Rounds"
        command="SetMaxRounds" number_of_elements="1" default_values="10000"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>
          Refinement stops with a warning after this many insertion batches.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Seed of the random choices (multiple-choice insertion, perturbation); the same seed
          gives the same mesh.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Threads" command="SetThreads" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024" />
        <Documentation>
          Threads for the restricted Delaunay updates (the oracle work after each batch);
          0 uses every core. The mesh for a given seed is the same whatever the count.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GenerateMesh" label="Generate Mesh"
        command="SetGenerateMesh" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Off: only analyse the input surface (the Surface Features output shows its
          patches, creases and feature vertices) without meshing. Useful to tune Feature
          Angle quickly.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RepairInput" label="Repair Input"
        command="SetRepairInput" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Repair a copy of the input before meshing, with CGAL's Polygon Mesh Processing:
          merge vertices closer than Repair Tolerance, remove degenerate and duplicated
          triangles, orient each sheet consistently (closed outermost sheets outward), stitch
          coincident borders, fill holes of at most Max Hole Edges edges, and resolve
          self-intersections (two overlapping closed surfaces become their union). One
          warning lists what changed; Surface Features then shows the repaired surface and
          its field data holds the counts (Repair...). Sharp edges given as lines are kept
          where both their endpoints survive; detected ones are detected again on the result.
          When the repaired surface still fails a check, the error names it and Surface
          Features holds the repaired triangles. The input itself is never modified. Off: an
          invalid input is an error (ending with a hint to turn this on).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="RepairTolerance" label="Repair Tolerance"
        command="SetRepairTolerance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Repair Input merges vertices closer than this distance, in the input's units.
          0 means automatic: 1e-6 of the input's bounding-box diagonal.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="RepairInput" value="1" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaxHoleEdges" label="Max Hole Edges"
        command="SetMaxHoleEdges" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Repair Input fills holes bounded by at most this many edges; a larger hole is an
          error that names one of its edges (an open surface is not guessed closed).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="RepairInput" value="1" />
        </Hints>
      </IntVectorProperty>

      <PropertyGroup label="Repair">
        <Property name="RepairInput" />
        <Property name="RepairTolerance" />
        <Property name="MaxHoleEdges" />
      </PropertyGroup>
      <PropertyGroup label="Sizing">
        <Property name="MaxEdgeLength" />
        <Property name="SizingArray" />
      </PropertyGroup>
      <PropertyGroup label="Approximation">
        <Property name="ApproximationError" />
        <Property name="ApproximationArray" />
      </PropertyGroup>
      <PropertyGroup label="Shape">
        <Property name="FacetShapeBound" />
        <Property name="TetShapeBound" />
      </PropertyGroup>
      <PropertyGroup label="Topology">
        <Property name="PreserveTopology" />
        <Property name="ManifoldBoundary" />
      </PropertyGroup>
      <PropertyGroup label="Features">
        <Property name="FeatureAngle" />
        <Property name="FeatureVertexArray" />
        <Property name="PatchIdArray" />
        <Property name="GenerateMesh" />
      </PropertyGroup>
      <PropertyGroup label="Optimization">
        <Property name="Optimizer" />
        <Property name="OptimizationIterations" />
        <Property name="FinalOptimizationIterations" />
        <Property name="LockingInterval" />
        <Property name="SizingGradation" />
      </PropertyGroup>
      <PropertyGroup label="Sliver removal">
        <Property name="PerturbSlivers" />
        <Property name="SliverBound" />
        <Property name="MaxPerturbationRounds" />
      </PropertyGroup>
      <PropertyGroup label="Limits">
        <Property name="MaxVertices" />
        <Property name="MaxRounds" />
        <Property name="Seed" />
        <Property name="Threads" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="IsoTet" />
        <Visibility replace_input="0" />
        <RepresentationType view="RenderView" type="Surface With Edges" port="0" />
        <RepresentationType view="RenderView" type="Surface With Edges" port="1" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
