"""Arrays: declaration, initialisers, element access and assignment, dimensions.

Expected values and which cases are errors were checked against POV-Ray 3.7
with #debug scenes.
"""
import pytest

from sdl import SceneError, parse_text
from sdl.arrays import PovArray
from sdl.loader import parse_declarations as declared
from tracer.shapes import Box, Sphere


def test_initialised_array_and_element_access():
    d = declared("""
        #declare A = array[3] {1, 2, 3}
        #declare S = A[0] + A[1] * 10 + A[2] * 100;
        #declare T = A[1.999];                    // subscripts are truncated (POV-Ray: 2)
    """)
    assert isinstance(d["A"], PovArray) and d["A"].dims == (3,)
    assert (d["S"], d["T"]) == (321.0, 2.0)


def test_two_dimensional_array():
    d = declared("""
        #declare M = array[2][3] { {1, 2, 3}, {4, 5, 6} };
        #declare E = M[1][2];
        #declare F = M[1.9][0.5];                 // POV-Ray: 4
        #declare N = dimensions(M);
        #declare D1 = dimension_size(M, 1);
        #declare D2 = dimension_size(M, 2);
        #declare D3 = dimension_size(M, 3);       // POV-Ray: 0 past the last dimension
    """)
    assert (d["E"], d["F"], d["N"], d["D1"], d["D2"], d["D3"]) == (6.0, 4.0, 2.0, 2.0, 3.0, 0.0)


def test_commas_between_initialisers_are_optional():
    # textures/patterns/tiling.pov leaves one out; POV-Ray accepts that, and a trailing comma
    d = declared("""
        #declare A = array[3] {1 2 3,}
        #declare B = array[2][2] {{1 2}, {3, 4,}, }
    """)
    assert d["A"].items == [1.0, 2.0, 3.0]
    assert d["B"].items == [1.0, 2.0, 3.0, 4.0]


def test_assignment_loops_and_defined():
    d = declared("""
        #declare A = array[5];
        #declare D0 = defined(A[2]);
        #declare I = 0;
        #while (I < 5)
          #declare A[I] = I * I;
          #declare I = I + 1;
        #end
        #local A[4] = -1;
        #declare D1 = defined(A[2]);
        #ifdef (A[3]) #declare D2 = 1; #else #declare D2 = 0; #end
    """)
    assert d["A"].items == [0.0, 1.0, 4.0, 9.0, -1.0]
    assert (d["D0"], d["D1"], d["D2"]) == (0.0, 1.0, 1.0)


def test_declare_copies_an_array():
    d = declared("""
        #declare A = array[3] {1, 2, 3}
        #declare B = A;
        #declare B[0] = 10;
    """)
    assert d["A"].items[0] == 1.0 and d["B"].items[0] == 10.0     # POV-Ray: A0=1 B0=10


def test_arrays_of_objects_vectors_and_textures():
    scene = parse_text("""
        #declare O = array[2] { sphere { 0, 1 }, box { 0, 1 } }
        #declare T = array[1] { texture { pigment { rgb <1, 0, 0> } } }
        #declare V = array[2] { <1, 2, 3>, <4, 5, 6> }
        object { O[0] translate V[1] }
        object { O[1] texture { T[0] } }
    """)
    a, b = scene.objects
    assert isinstance(a.target, Sphere) and isinstance(b.target, Box)
    assert tuple(a.transform.point([[0, 0, 0]])[0]) == (4, 5, 6)
    assert tuple(b.texture.pigment.color[:3]) == (1, 0, 0)


def test_array_in_a_macro():
    d = declared("""
        #macro Sum(Arr)
          #local S = 0;
          #local I = 0;
          #while (I < dimension_size(Arr, 1))
            #local S = S + Arr[I];
            #local I = I + 1;
          #end
          S
        #end
        #declare A = array[4] {1, 2, 3, 4}
        #declare R = Sum(A);
        #local L = array[2] {7, 8}
        #declare R2 = Sum(L);
    """)
    assert (d["R"], d["R2"]) == (10.0, 15.0)


@pytest.mark.parametrize("text, where, message", [
    ("#declare A = array[3] {1,2,3}\n#declare X = A[3];", "2:16", "out of range"),
    ("#declare A = array[3] {1,2,3}\n#declare X = A[-1];", "2:16", "negative array subscript"),
    ("#declare A = array[3] {1,2,3}\n#declare X = A[-0.5];", "2:16", "negative array subscript"),
    ("#declare A = array[2] {1,2}\n#declare A[2] = 5;", "2:12", "out of range"),
    ("#declare A = array[3][2];\n#declare X = A[2][1];", "2:14",
     "attempt to access uninitialized array element A[2][1]"),
    ("#declare A = array[3] {1,2};", "1:23", "has 2 elements but the dimension has size 3"),
    ("#declare A = array[3] {1,2,3,4};", "1:23", "has 4 elements"),
    ("#declare A = array[2][2] {{1,2},{3,4}}\n#declare X = A[1];", "2:18", "expected '['"),
    ("#declare A = array[0];", "1:20", "at least 1"),
    ("#declare A = array[2] {1, <1,2,3>}", "1:27", "holds floats"),
    ("#declare A = array[2] {1,2}\n#declare A[1] = sphere {0, 1}", "2:17", "holds floats"),
    ("#declare B = 1;\n#declare B[0] = 1;", "2:11", "'B' is not an array"),
])
def test_array_errors(text, where, message):
    # POV-Ray rejects all of these (subscript out of range, negative subscript,
    # uninitialized element, wrong initialiser count, mixed element types)
    with pytest.raises(SceneError) as e:
        declared(text, "t.pov")
    assert str(e.value).startswith(f"t.pov:{where}: ")
    assert message in str(e.value)


def test_an_array_holds_one_identifier_type_as_povray_types_them():
    """POV-Ray's array keeps one identifier type: any pigment goes in an array of pigments (a
    colour, a pattern, an average ...), any normal in one of normals, light sources with objects."""
    scene = parse_text("#version 3.7;\n"
                       "#declare P = array[3] { pigment { rgb 1 }, pigment { bozo }, pigment { average pigment_map {"
                       " [1 rgb 1] [1 rgb 0] } } }\n"
                       "#declare N = array[3] { normal { bumps }, normal { facets }, normal { pigment_pattern { bozo } } }\n"
                       "#declare O = array[2] { sphere { 0, 1 }, light_source { 0, 1 } }\n"
                       "object { O[0] pigment { P[1] } normal { N[1] } }\nobject { O[1] }", "t.pov")
    assert len(scene.objects) == 1 and len(scene.lights) == 1
    assert scene.objects[0].texture.normal.kind == "facets"
    for text, message in [
        ("#declare A = array[2] { pigment { rgb 1 }, normal { bumps } }", "holds pigments: cannot assign a normal"),
        ("#declare A = array[2] { normal { bumps }, texture { pigment { rgb 1 } } }",
         "holds normals: cannot assign a texture"),
        ("#declare A = array[2] { sphere { 0, 1 }, pigment { rgb 1 } }", "holds objects: cannot assign a pigment"),
    ]:
        with pytest.raises(SceneError, match=message):
            parse_text("#version 3.7;\n" + text, "t.pov")
