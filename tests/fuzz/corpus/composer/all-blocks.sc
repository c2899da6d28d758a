Composer format 2.1 ascii
point_light {
  position 1 2 3
  color 1 0.5 0.25
}
camera {
  position 0 0 10
  viewDirection 0 0 -1
  focalDistance 10
  orthoUp 0 1 0
  verticalFOV 0.5
}
directional_light { direction 0 -1 0 color 0.1 0.2 0.3 }
spot_light {
  position 0 5 0 direction 0 -1 0 color 1 1 1
  dropOffRate 1.5 cutOffAngle 0.4
}
sphere {
  name NULL
  numMaterials 1
  material { diffColor 1 0 0 ambColor 0 0 0 specColor 0 0 0 emisColor 0 0 0 shininess 0 ktran 0 }
  origin 0 0 0 radius 2
  xaxis 1 0 0 xlength 1
  yaxis 0 1 0 ylength 0.5
  zaxis 0 0 1 zlength 1
}
poly_set {
  name "textured quad"
  numMaterials 2
  material { diffColor 0 1 0 ambColor 0.2 0.2 0.2 specColor 1 1 1 emisColor 0 0 0 shininess 0.5 ktran 0 }
  material { diffColor 0 0 1 ambColor 0.2 0.2 0.2 specColor 1 1 1 emisColor 0 0 0 shininess 0.5 ktran 0.25 }
  type POLYSET_QUAD_MESH
  normType PER_VERTEX_NORMAL
  materialBinding PER_VERTEX_MATERIAL
  hasTextureCoords TRUE
  rowSize 2
  numPolys 1
  poly {
    numVertices 4
    pos -1 -1 3 norm 0 0 1 materialIndex 0 s 0 t 0
    pos 1 -1 3 norm 0 0 1 materialIndex 1 s 1 t 0
    pos 1 1 3 norm 0 0 1 materialIndex 1 s 1 t 1
    pos -1 1 3 norm 0 0 1 materialIndex 0 s 0 t 1
  }
}
