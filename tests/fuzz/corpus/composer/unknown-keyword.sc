Composer format 2.1 ascii
cone {
}
