MODULE Records
    ! Record components and array elements: an array of pos updated in place.
    CONST num N := 20000;
    VAR pos pts{100};

    PROC main()
        VAR num acc := 0;
        FOR rep FROM 1 TO N DO
            FOR k FROM 1 TO 100 DO
                pts{k}.x := (pts{k}.x + k) MOD 1000;
                pts{k}.y := pts{k}.x + rep MOD 7;
                acc := (acc + pts{k}.y) MOD 65521;
            ENDFOR
        ENDFOR
        TPWrite "records " \Num:=acc;
    ENDPROC
ENDMODULE
