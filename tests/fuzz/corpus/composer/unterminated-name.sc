Composer format 2.1 ascii
poly_set {
  name "abc
}
