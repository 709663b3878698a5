"""What notebooks 00-02 and 10 show of Part 1: the tables under the pictures (:mod:`.tables`),
the measurements (:mod:`.measurements`), the pictures and slider panels (:mod:`.views`,
:mod:`.pictures`) and the going-further measurements (:mod:`.further`)."""
