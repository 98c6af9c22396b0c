// fuzz seed 4, case 67 (minimised): the element count of array[1e308][100000] overflowed a
// float in its message (an internal error without a place)
#declare FZA = array[1e308][100000];
