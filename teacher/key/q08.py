def filtered_read(table):
    import numpy as np
    row_before = np.roll(table, 1, axis=0)   # the texture repeats: row −1 is the last row
    return (table + np.roll(table, 1, axis=1) + row_before + np.roll(row_before, 1, axis=1)) / 4
