/*--- mgr-fragment
name: unwarped
doc: "The sample's position before any warp. Wire it into a fetch's position (e.g. sample's) so that what it reads, such as a dose grid, stays fixed in world while the anatomy moves (the seed's Program 27)."
stage: warp
inputs:
  unwarped: {type: vec3, builtin: unwarped, doc: "The ray's point, world mm, before warps."}
outputs:
  position: {type: vec3, doc: "The same point, for another fragment's position input."}
---*/
void mgr_unwarped(vec3 unwarped, out vec3 position)
{
    position = unwarped;
}
