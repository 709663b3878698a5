def tangent_bitangent(E1, E2, dUV1, dUV2):
    det = dUV1[0] * dUV2[1] - dUV2[0] * dUV1[1]
    T = (dUV2[1] * E1 - dUV1[1] * E2) / det
    B = (-dUV2[0] * E1 + dUV1[0] * E2) / det
    return T, B
