"""Macro parameters by reference and POV-Ray 3.7's #declare scoping.

Every expected value here was checked against POV-Ray 3.7.0.10 with #debug.
"""
import pytest

from sdl import SceneError
from sdl.loader import parse_declarations as declared


def test_bare_identifier_argument_is_by_reference():
    d = declared("""
        #macro Set(P) #declare P = 5; #end
        #macro SetL(P) #local P = 7; #end
        #declare A = 1; Set(A)          // POV-Ray: A=5
        #declare B = 1; SetL(B)         // POV-Ray: B=7 (#local assigns through too)
        #declare C = 1; Set(C + 0)      // an expression: a copy, C=1
        #declare D = 1; Set((D))        // parenthesised: a copy, D=1
    """)
    assert (d["A"], d["B"], d["C"], d["D"]) == (5.0, 7.0, 1.0, 1.0)
    assert "P" not in d                 # POV-Ray: no global P is made


def test_reference_through_nested_macros_and_repeated_calls():
    d = declared("""
        #macro Inc(P) #declare P = P + 1; #end
        #macro Outer(Q) Inc(Q) #end
        #declare E = 1; Inc(E) Inc(E)   // POV-Ray: 3
        #declare F = 10; Outer(F)       // POV-Ray: 11
    """)
    assert (d["E"], d["F"]) == (3.0, 11.0)


def test_reference_to_a_macro_local_and_an_array_element():
    d = declared("""
        #macro SetG(P) #declare P = 5; #end
        #macro Loc() #local H = 1; SetG(H) #declare Out = H; #end
        Loc()                            // POV-Ray: H=5
        #declare Arr = array[3] {1, 2, 3}
        SetG(Arr[1])                     // POV-Ray: Arr[1]=5
        #declare V = <1, 2, 3>;
        SetG(V)                          // the new value may be of another type: V=5
    """)
    assert d["Out"] == 5.0
    assert d["Arr"].items == [1.0, 5.0, 3.0]
    assert d["V"] == 5.0


def test_reference_binds_the_callers_identifier_not_the_name():
    d = declared("""
        #declare Z = 1;
        #macro R(P) #local Z = 2; #declare P = 9; #end
        R(Z)                             // POV-Ray: Z=9 (the macro's own Z is another)
    """)
    assert d["Z"] == 9.0


def test_by_value_parameter_assigned_inside_the_macro():
    d = declared("""
        #macro Set(P) #declare P = 5; #declare Inside = P; #end
        #declare C = 1;
        Set(C + 0)                       // POV-Ray: inside=5, C=1
    """)
    assert (d["Inside"], d["C"]) == (5.0, 1.0)


def test_vector_arguments_with_commas():
    d = declared("""
        #macro Two(P, Q) #declare P = Q.y; #end
        #declare A = 0;
        Two(A, <1, 2, 3>)
        #declare B = 0;
        #declare Nb = 2;
        Two(B, <1, Nb, 3>)               // Nb inside a vector is not an argument
    """)
    assert (d["A"], d["B"], d["Nb"]) == (2.0, 2.0, 2.0)


def test_undef_of_a_reference_parameter_leaves_the_caller():
    d = declared("""
        #macro N(P) #undef P #ifdef (P) #declare Gone = 0; #else #declare Gone = 1; #end #end
        #declare K = 4;
        N(K)                             // POV-Ray: P gone, K still
    """)
    assert (d["Gone"], d["K"]) == (1.0, 4.0)


def test_declare_assigns_the_nearest_existing_identifier():
    # POV-Ray 3.7: #declare of a name a macro holds locally (anywhere up the
    # calls) assigns that local; only a new name goes to the global table
    d = declared("""
        #macro B() #declare Y = 2; #end
        #macro A() #local Y = 1; B() #declare AY = Y; #end
        A()                              // POV-Ray: A Y=2, Y undefined outside
        #declare G = 1;
        #macro C() #local G = 5; #declare G = 6; #declare CG = G; #end
        C()                              // POV-Ray: C G=6, G=1
    """)
    assert d["AY"] == 2.0 and "Y" not in d
    assert (d["CG"], d["G"]) == (6.0, 1.0)


def test_local_loop_counter_updated_by_declare():
    # with #declare writing a new global, this loop would never end
    d = declared("""
        #macro Count(N)
          #local I = 0;
          #while (I < N) #declare I = I + 1; #end
          I
        #end
        #declare R = Count(4);
    """)
    assert d["R"] == 4.0 and "I" not in d


def test_undeclared_identifier_as_argument():
    # POV-Ray: "Cannot pass uninitialized identifier as macro parameter"
    with pytest.raises(SceneError, match=r"t.pov:2:13: unknown identifier 'NewVar'"):
        declared("#macro Und(P) #declare P = 3; #end\n        Und(NewVar)", "t.pov")


def test_commas_between_macro_arguments_may_be_left_out_as_in_povray():
    # as shapes.inc's callers write it: an object argument, then the next without a comma
    d = declared("""
        #macro Pick(O, A, B) #declare Got = A + 2 * B; #end
        Pick(sphere { 0, 1 } -y, <0, 1, 0>)
        #declare G1 = Got;
        Pick(sphere { 0, 1 }, 1 -2, 5)      // '1 -2' reads as one expression: -1
        #declare G2 = Got;
    """)
    assert list(d["G1"]) == [0.0, 1.0, 0.0] and d["G2"] == 9.0


def test_a_declared_string_ends_before_a_macro_call_on_the_next_line():
    d = declared("""
        #macro Show(S) #declare Shown = concat("[", S, "]"); #end
        #declare Note = ""
        Show(Note)
        #declare G = 0.25;
        #declare Grey = color red G green G blue G      // a colour keyword takes the name after it
        #declare Red = Grey.red
    """)
    assert d["Shown"] == "[]" and d["Red"] == 0.25


def test_a_local_whose_value_ends_inside_a_macro_body_is_the_callers():
    # POV-Ray chooses the symbol table where #local starts (tracevines.pov's FindTmp returns 'Q;'
    # from inside an #if); printed by POV-Ray 3.7: 2,4,6 and 0,0,0
    d = declared("""
        #macro F(A)
          #local Q = <1, 2, 3> * A;
          #if (A > 0) Q; #else <0, 0, 0>; #end
        #end
        #local V = F(2)
        #declare W = F(0)
        #declare Seen = vlength(V);
    """)
    assert list(d["V"]) == [2.0, 4.0, 6.0] and list(d["W"]) == [0.0, 0.0, 0.0] and d["Seen"] > 0


def test_parameter_lists_as_povray_reads_them():
    """POV-Ray 3.7 reads a parameter list's commas as optional (shapes3.inc's Rounded_Tube ends its
    list with one) and lets a parameter reuse a declared name (POV-Ray printed 3, 12 and 11)."""
    d = declared("""
        #declare Pos = <1, 2, 3>;
        #macro Trailing(X, Y,) X + Y #end
        #macro Bare(X Y) X * Y #end
        #macro Hiding(Pos, R) Pos + R #end
        #declare A = Trailing(1, 2);
        #declare B = Bare(3, 4);
        #declare C = Hiding(5, 6);
    """)
    assert (d["A"], d["B"], d["C"]) == (3.0, 12.0, 11.0)
