MODULE SeedExample
    ! The routine examples of the lecture notes (figures 9.15 to 9.19), with the parameter list
    ! commas and the `{*}` open-array brackets RAPID requires.
    VAR num a1{3} := [1, 2, 3];
    VAR num a2{3} := [0, 0, 0];

    PROC main()
        TPWrite NumToStr(a2{1}, 2);
        TPWrite NumToStr(a2{2}, 2);
        TPWrite NumToStr(a2{3}, 2);
        arrayCopy a1, a2;
        TPWrite NumToStr(a2{1}, 2);
        TPWrite NumToStr(a2{2}, 2);
        TPWrite NumToStr(a2{3}, 2);
        TPWrite NumToStr(sum(12,24), 2);
        SwitchTest;
        SwitchTest \on;
        SwitchTest \middle \on;
        SwitchTest \off \middle \on;
    ENDPROC

    PROC SwitchTest(\switch on, \switch off, \switch middle)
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
ENDMODULE
