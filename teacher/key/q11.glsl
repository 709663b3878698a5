// Q11, notebook 05's target: three terms of the report's composite, each of weight 1, the
// horizontal pillar moved to the other side (x = −1, z = 1), where the builder cannot put it
// (no picture of the report shows this combination)
float f = 0.0;
f += 1.0 / max(length(ws.xz - vec2(-1.0, 1.0)), 0.001) - 1.0;  // horizontal pillar
f -= 1.0 / max(length(ws.xy), 0.001) - 2.5;                    // hollow centre
f -= dot(ws.xy, ws.xy);                                        // falloff
return f;
