Composer format 2.1 ascii
poly_set {
  name "gradient floor"
  numMaterials 4
  material {
    diffColor 1 0 0
    ambColor 0 0 0
    specColor 0 0 0
    emisColor 0 0 0
    shininess 0
    ktran 0
  }
  material {
    diffColor 0 1 0
    ambColor 0 0 0
    specColor 0 0 0
    emisColor 0 0 0
    shininess 0
    ktran 0
  }
  material {
    diffColor 0 0 1
    ambColor 0 0 0
    specColor 0 0 0
    emisColor 0 0 0
    shininess 0
    ktran 0
  }
  material {
    diffColor 1 1 1
    ambColor 0 0 0
    specColor 0 0 0
    emisColor 0 0 0
    shininess 0
    ktran 0
  }
  type POLYSET_FACE_SET
  normType PER_FACE_NORMAL
  materialBinding PER_VERTEX_MATERIAL
  hasTextureCoords FALSE
  rowSize 0
  numPolys 4
  poly {
    numVertices 4
    pos -3 -1 -20
    materialIndex 0
    pos -3 -1 4
    materialIndex 1
    pos 3 -1 4
    materialIndex 2
    pos 3 -1 -20
    materialIndex 3
  }
  poly {
    numVertices 3
    pos -1.5 -1 -1
    materialIndex 0
    pos 1.5 -1 -1
    materialIndex 1
    pos 0 1.5 -6
    materialIndex 2
  }
  poly {
    numVertices 3
    pos 0.5 -0.5 1
    materialIndex 3
    pos 2.5 -0.8 -3
    materialIndex 2
    pos 1.5 1.2 -9
    materialIndex 0
  }
  poly {
    numVertices 4
    pos -2.8 -0.9 0.5
    materialIndex 1
    pos -0.6 -0.9 0.5
    materialIndex 3
    pos -0.6 0.9 -12
    materialIndex 0
    pos -2.8 0.9 -12
    materialIndex 2
  }
}
