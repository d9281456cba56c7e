MODULE MathDnumArea
    ! Vector geometry, MirPos and the dnum functions, with the manual's examples where it has
    ! them, and their errors (each handled, then TRYNEXT).
    VAR pos p1 := [0, 0, 0];
    VAR pos p2 := [4, 5, 6];
    PERS wobjdata mirror := [FALSE, TRUE, "", [[0, 0, 0], [1, 0, 0, 0]], [[0, 0, 0], [1, 0, 0, 0]]];
    PERS wobjdata shifted := [FALSE, TRUE, "", [[0, 0, 100], [1, 0, 0, 0]], [[0, 0, 0], [1, 0, 0, 0]]];
    PERS wobjdata table := [FALSE, TRUE, "", [[500, 0, 0], [1, 0, 0, 0]], [[0, 0, 0], [1, 0, 0, 0]]];

    PROC main()
        VAR robtarget rt := [[100, 200, 300], [1, 0, 0, 0], [0, 0, 0, 0], [9E9, 9E9, 9E9, 9E9, 9E9, 9E9]];
        VAR robtarget mt;
        VAR num no;
        VAR dnum d;
        ! Distance: the manual's example, sqrt(4*4 + 5*5 + 6*6).
        TPWrite "Distance=" \Num:=Distance(p1, p2);
        TPWrite "CrossProd x*y=" \Pos:=CrossProd([1, 0, 0], [0, 1, 0]);
        TPWrite "CrossProd=" \Pos:=CrossProd([1, 2, 3], [4, 5, 6]);
        ! MirPos in the world xy-plane: z changes sign, the tool's x and z axes are mirrored.
        mt := MirPos(rt, mirror);
        TPWrite "MirPos trans=" \Pos:=mt.trans;
        TPWrite "MirPos rot=" \Orient:=mt.rot;
        mt := MirPos(rt, mirror \MirY);
        TPWrite "MirPos \\MirY rot=" \Orient:=mt.rot;
        ! A plane 100 mm up: z 300 becomes -100.
        mt := MirPos(rt, shifted);
        TPWrite "MirPos shifted=" \Pos:=mt.trans;
        ! The point in a work object 500 mm along x; the result is in the same work object.
        mt := MirPos(rt, shifted \WObj:=table);
        TPWrite "MirPos \\WObj=" \Pos:=mt.trans;
        TPWrite "MirPos keeps robconf=" \Num:=mt.robconf.cf1;
        ! The dnum functions keep the digits a num loses.
        TPWrite "SinDnum(30)=" + DnumToStr(SinDnum(30), 15);
        TPWrite "CosDnum(60)=" + DnumToStr(CosDnum(60), 15);
        TPWrite "TanDnum(45)=" + DnumToStr(TanDnum(45), 15);
        TPWrite "ASinDnum(0.5)=" + DnumToStr(ASinDnum(0.5), 12);
        TPWrite "ACosDnum(0.5)=" + DnumToStr(ACosDnum(0.5), 12);
        TPWrite "ATanDnum(1)=" + DnumToStr(ATanDnum(1), 12);
        TPWrite "ATan2Dnum(1,-1)=" + DnumToStr(ATan2Dnum(1, -1), 12);
        TPWrite "PowDnum(2,40)=" + DnumToStr(PowDnum(2, 40), 0);
        TPWrite "SqrtDnum(2)=" + DnumToStr(SqrtDnum(2), 15);
        d := 1234567.891234;
        TPWrite "RoundDnum=" + DnumToStr(RoundDnum(d \Dec:=3), 6);
        TPWrite "TruncDnum=" + DnumToStr(TruncDnum(d \Dec:=3), 6);
        TPWrite "RoundDnum(-2.5)=" + DnumToStr(RoundDnum(-2.5), 1);
        TPWrite "TruncDnum(-2.7)=" + DnumToStr(TruncDnum(-2.7), 1);
        ! A 32-bit group: a num holds only 23 bits exactly.
        TPWrite "GInputDnum=" + DnumToStr(GInputDnum(gi32), 0);
        SetGO go1, 200;
        TPWrite "GOutputDnum=" + DnumToStr(GOutputDnum(go1), 0);
        ! The errors.
        d := SqrtDnum(-1);
        d := ASinDnum(2);
        d := ACosDnum(-1.5);
        d := PowDnum(-8, 0.5);
        d := RoundDnum(d \Dec:=16);
        d := TruncDnum(d \Dec:=1.5);
        TPWrite "done";
    ERROR
        TPWrite "error " + ValToStr(ERRNO = ERR_ARGVALERR) + ": ERR_ARGVALERR";
        TRYNEXT;
    ENDPROC
ENDMODULE
