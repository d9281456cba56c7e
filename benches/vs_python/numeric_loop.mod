MODULE NumericLoop
    ! Integer arithmetic in a tight loop; every value stays exact in num (|x| < 8388608).
    CONST num N := 3000000;

    PROC main()
        VAR num acc := 0;
        VAR num t := 0;
        FOR i FROM 1 TO N DO
            t := i MOD 1000;
            acc := (acc + t * t + 3 * t) MOD 65521;
        ENDFOR
        TPWrite "numeric_loop " \Num:=acc;
    ENDPROC
ENDMODULE
