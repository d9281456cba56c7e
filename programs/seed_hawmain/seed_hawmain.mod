MODULE HAWMain
    ! The RAPID examples of the lecture notes (section 9.13), gathered into one module.

    VAR num globaleZahl := 42;
    TASK VAR num imTaskGueltigeZahl := 23;
    LOCAL VAR num lokaleUnwichtigeZahl := 13;
    PERS pos pHome1 := [300, 300, 300];
    CONST num euler := 2.7182;

    CONST jointtarget jzero := [[0, 0, 0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST jointtarget jHome1 := [[0, 0, 0, 0, 30, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p10 := [[374, 0, 630], [0.707107, 0, 0.707107, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p20 := [[374, 100, 580], [0.707107, 0, 0.707107, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    CONST robtarget p30 := [[374, 0, 530], [0.707107, 0, 0.707107, 0], [0, 0, 0, 0], [9E+09, 9E+09, 9E+09, 9E+09, 9E+09, 9E+09]];
    VAR clock timer1;

    PROC main()
        VAR num chosenFunction; !Var decl. am Anfang!!!
        VAR num a1{3} := [1, 2, 3];
        VAR num a2{3} := [0, 0, 0];

        chosenFunction := 1;
        SwitchTest \on;
        SwitchTest \off \middle;

        TPWrite NumToStr(a2{1}, 2);
        TPWrite NumToStr(a2{2}, 2);
        TPWrite NumToStr(a2{3}, 2);

        arrayCopy a1, a2;

        TPWrite NumToStr(a2{1}, 2);
        TPWrite NumToStr(a2{2}, 2);
        TPWrite NumToStr(a2{3}, 2);

        TPWrite NumToStr(sum(12,24), 2);

        MoveAbsJ jHome1, vmax, fine, tool0;
        MoveJ p10, vmax, fine, tool0;
        MoveL p30, vmax, fine, tool0;
        MoveC p20, p10, vmax, fine, tool0;
        MoveZero;
    ENDPROC

    PROC moveToXY(\num par1)
        IF Present(par1) THEN
            MoveL Offs(p10, par1, par1, 0), v100, fine, tool0;
        ENDIF
    ENDPROC

    PROC SwitchTest(\switch on \switch off \switch middle)
        IF Present(middle) THEN
            TPWrite "Middle on";
        ENDIF
        IF Present(off) THEN
            TPWrite "Off on";
        ENDIF
        IF Present(on) THEN
            TPWrite "On on";
        ENDIF
    ENDPROC

    PROC arrayCopy(VAR num arr1{*}, VAR num arr2{*})
        FOR i FROM 1 TO dim(arr1, 1) DO
            arr2{i} := arr1{i};
        ENDFOR
    ENDPROC

    FUNC num sum(num arg1, num arg2)
        RETURN arg1 + arg2;
    ENDFUNC

    TRAP exceptionHandler
        TPWrite "exception handled";
        RETURN;
    ENDTRAP

    PROC MoveZero()
        VAR num diffTime;
        ClkReset timer1;
        ClkStart timer1;
        MoveAbsJ jzero, vmax, fine, tool0;
        ClkStop timer1;
        diffTime := ClkRead(timer1);
        TPWrite "Gemessene Zeit: " + NumToStr(diffTime, 2) + "s";
    ENDPROC
ENDMODULE
