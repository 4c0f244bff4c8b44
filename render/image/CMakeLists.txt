# render/image: PNG I/O and the image comparator (filled in by the golden-image work).
