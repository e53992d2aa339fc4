/*--- mgr-fragment
name: typo
doc: A fragment with a deliberate mistake on line 12, for the error-mapping test.
stage: classify
inputs:
  value: {type: float}
outputs:
  color: {type: vec4}
---*/
void mgr_typo(float value, out vec4 color)
{
    color = vec4(valeu);
}
