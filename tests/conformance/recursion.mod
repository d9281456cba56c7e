MODULE RecursionArea
    PROC main()
        TPWrite "down";
        Down 1;
    ENDPROC

    PROC Down(num n)
        Down n + 1;
    ENDPROC
ENDMODULE
