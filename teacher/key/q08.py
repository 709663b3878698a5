def filtered_read(table):
    import numpy
    row_before = numpy.roll(table, 1, axis=0)   # the texture repeats: row −1 is the last row
    return (table + numpy.roll(table, 1, axis=1) + row_before
            + numpy.roll(row_before, 1, axis=1)) / 4
