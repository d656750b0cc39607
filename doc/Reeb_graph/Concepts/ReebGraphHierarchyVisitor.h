/*!
\ingroup PkgReebGraphConcepts
\cgalConcept

The concept `ReebGraphHierarchyVisitor` describes the visitor that
`CGAL::compute_reeb_graph_hierarchy()` calls after it has processed each saddle: the
saddles are processed one at a time in a given order, and after step `k` the mesh is cut
along the critical loops of the first `k` saddles only (paper, sections 2.3 and 4.2).

The visitor is passed by reference and may keep state; a step object is only valid during the
call.

\cgalHasModel `CGAL::Reeb_graph_hierarchy_default_visitor`, whose function does nothing;
derive from it and override what you need.

\sa `CGAL::Reeb_graph_hierarchy_step`, `CGAL::Reeb_graph_hierarchy_region`, `CGAL::Reeb_graph_adjacency_graph`
*/
class ReebGraphHierarchyVisitor
{
public:
  /// \name Operations
  /// @{

  /*!
    called after the saddle `step.saddle` (an input vertex index) has been processed, the
    `step.step`-th one (`1` for the first). `step.regions` are the regions of the mesh cut
    along the critical loops of the saddles processed so far, with their number of faces,
    boundary components (all of them and those along critical loops), genus and area; their
    total genus decreases to 0 as the saddles of the handles are processed. `step.adjacency` is
    the adjacency graph \f$ A_k \f$: the regions first, then the extrema and the processed
    saddles, with an arc from each region to the critical points that bound it from above and
    from each critical point to the regions above it.
  */
  void after_saddle(const CGAL::Reeb_graph_hierarchy_step& step);

  /// @}
};
