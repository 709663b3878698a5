// The invocation's place in a dispatch over a flat range of invocations, which compute.py's
// _dispatch folds into y past the 65535 work groups a dimension is guaranteed.
uint flat_index() {
    return gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x;
}
