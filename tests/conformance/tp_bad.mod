MODULE TpBadArea
    PROC main()
        VAR num n;
        TPReadNum n, "Number?";
        TPWrite "n=" \Num:=n;
        TPReadNum n, "Another number?";
    ENDPROC
ENDMODULE
